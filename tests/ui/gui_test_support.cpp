#include "gui_test_support.h"

#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>

#include <cstdlib>

#include "core/sample/molar_generator.h"
#include "core/sample/off_writer.h"

namespace meshwire::test {

vtkSmartPointer<vtkPolyData> sphereWithHeight(double radius, int resolution) {
  vtkNew<vtkSphereSource> source;
  source->SetRadius(radius);
  source->SetThetaResolution(resolution);
  source->SetPhiResolution(resolution);
  source->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(source->GetOutput());
  vtkNew<vtkDoubleArray> height;
  height->SetName("height");
  height->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i) {
    height->SetValue(i, mesh->GetPoint(i)[1]);
  }
  mesh->GetPointData()->AddArray(height);
  return mesh;
}

PixelStats pixelStats(const QImage& image, const QColor& background, int tolerance) {
  PixelStats stats;
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  const long total = static_cast<long>(rgb.width()) * rgb.height();
  if (total == 0) {
    return stats;
  }
  long foreground = 0;
  long black = 0;
  double luma = 0.0;
  for (int y = 0; y < rgb.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
    for (int x = 0; x < rgb.width(); ++x) {
      const int r = qRed(line[x]);
      const int g = qGreen(line[x]);
      const int b = qBlue(line[x]);
      if (r < 16 && g < 16 && b < 16) {
        ++black;
      }
      if (std::abs(r - background.red()) > tolerance ||
          std::abs(g - background.green()) > tolerance ||
          std::abs(b - background.blue()) > tolerance) {
        ++foreground;
        luma += 0.299 * r + 0.587 * g + 0.114 * b;
        if (r - b > 60) {
          ++stats.redDominant;
        }
        if (b - r > 60) {
          ++stats.blueDominant;
        }
      }
    }
  }
  stats.foregroundShare = static_cast<double>(foreground) / static_cast<double>(total);
  stats.blackShare = static_cast<double>(black) / static_cast<double>(total);
  stats.meanForegroundLuma = foreground > 0 ? luma / static_cast<double>(foreground) : 0.0;
  return stats;
}

core::SampleMesh writeSmallMolar(const std::string& path) {
  core::SampleMesh molar = core::generateMolar({.resolution = 60});
  core::writeOff(path, molar.geometry);
  return molar;
}

}  // namespace meshwire::test
