// Shared helpers for the GUI tests: an analytic sphere with a height array, and pixel counts of
// a rendered frame against the known flat background.
#pragma once

#include <vtkSmartPointer.h>

#include <QColor>
#include <QImage>
#include <string>

#include "core/sample/sample_mesh.h"

class vtkPolyData;

namespace meshwire::test {

// A UV sphere (vtkSphereSource) of the given radius centred at the origin, with a point array
// "height" holding each point's y coordinate.
vtkSmartPointer<vtkPolyData> sphereWithHeight(double radius = 1.0, int resolution = 32);

struct PixelStats {
  double foregroundShare = 0.0;  // pixels differing from the background by more than the tolerance
  double blackShare = 0.0;       // pixels with every channel below 16
  double meanForegroundLuma = 0.0;
  int redDominant = 0;   // foreground pixels with red - blue > 60
  int blueDominant = 0;  // foreground pixels with blue - red > 60
};

PixelStats pixelStats(const QImage& image, const QColor& background, int tolerance = 12);

// The small molar the GUI tests open (`sample molar` at resolution 60), written as OFF to path.
core::SampleMesh writeSmallMolar(const std::string& path);

}  // namespace meshwire::test
