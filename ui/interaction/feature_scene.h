// What the tool draws over the mesh (paper Sec. 4, Figs. 4-6): the snapped cursor marker and its
// trajectory, the live path, the features' raw paths, smoothed curves and seeds, the livelane
// window sphere, the scissors shortest-path tree and the selected region. VTK only, no Qt.
#pragma once

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <vector>

#include "ui/document/document.h"

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace meshwire::ui {

class FeatureScene {
 public:
  explicit FeatureScene(vtkRenderer* renderer);
  ~FeatureScene();
  FeatureScene(const FeatureScene&) = delete;
  FeatureScene& operator=(const FeatureScene&) = delete;

  // Rebuilds the feature actors (paths, curves, seeds, region) from the document.
  void updateFeatures(const Document& document);
  // Marker, trajectory, live path, window sphere and tree from the last hover.
  void updateLive(Document& document);
  void clear();

  // The live path as drawn (point ids are the mesh vertices, in order): tests read it.
  vtkPolyData* livePathData() const;
  vtkActor* markerActor() const { return marker_; }
  vtkActor* windowActor() const { return window_; }
  vtkActor* treeActor() const { return tree_; }
  vtkActor* regionActor() const { return region_; }
  // One per feature: the raw path (a tube in the feature colour).
  const std::vector<vtkSmartPointer<vtkActor>>& featurePathActors() const { return paths_; }

  // Colours of user and automatic seeds.
  static constexpr double kUserSeed[3] = {1.0, 1.0, 0.2};
  static constexpr double kAutoSeed[3] = {0.1, 0.9, 1.0};

 private:
  void removeFeatureActors();
  vtkSmartPointer<vtkActor> lineActor(vtkPolyData* data, const double rgb[3], double width);
  vtkSmartPointer<vtkActor> tubeActor(vtkPolyData* data, const double rgb[3], double radius);
  // Point scalars BAC (one value per point of the line's data) and a lookup table on its
  // mapper.
  static void colorByBac(vtkActor* actor, vtkPolyData* data, const std::vector<float>& bacAlong);
  double lift(const Document& document) const;

  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkActor> marker_, trajectory_, live_, window_, tree_, region_;
  vtkSmartPointer<vtkPolyData> liveData_, trajectoryData_, treeData_, regionData_;
  std::vector<vtkSmartPointer<vtkActor>> paths_, curves_, seeds_;
  VertexId treeRoot_ = -1;
  uint64_t treeRevision_ = 0;
};

}  // namespace meshwire::ui
