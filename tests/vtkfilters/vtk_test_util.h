// Helpers shared by the vtkfilters tests: a scratch directory, small files, VTK writers.
#pragma once

#include <vtkCommand.h>
#include <vtkObject.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/mesh/mesh_types.h"

namespace meshwire::test {

// A fresh directory per test process, removed at exit.
std::string scratchDir();
std::string writeFile(const std::string& name, const std::string& content);
std::string readFileText(const std::string& path);
// ASCII OFF text of a geometry.
std::string offText(const core::MeshGeometry& geometry);

// Records VTK ErrorEvent text from the objects it observes.
class ErrorObserver : public vtkCommand {
 public:
  static ErrorObserver* New() { return new ErrorObserver; }
  void Execute(vtkObject*, unsigned long event, void* callData) override {
    if (event == vtkCommand::ErrorEvent && callData)
      errors.emplace_back(static_cast<const char*>(callData));
  }
  std::string all() const {
    std::string text;
    for (const auto& e : errors) text += e + "\n";
    return text;
  }
  std::vector<std::string> errors;
};

}  // namespace meshwire::test
