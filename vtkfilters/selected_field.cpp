// chooseState: upstream state, own state, or own state with the user's array imposed.
#include "vtkfilters/selected_field.h"

#include <vtkAlgorithm.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkInformation.h>
#include <vtkPolyData.h>

#include <vector>

#include "core/mesh/errors.h"
#include "vtkfilters/polydata_convert.h"

namespace meshwire::vtk {
namespace {

// The selected array's name: the one it was selected by, else its own (attribute selection).
std::string selectedName(vtkAlgorithm* filter, vtkDataArray* selected) {
  vtkInformation* info = filter->GetInputArrayInformation(0);
  if (info && info->Has(vtkDataObject::FIELD_NAME())) return info->Get(vtkDataObject::FIELD_NAME());
  return selected && selected->GetName() ? selected->GetName() : "";
}

std::vector<float> readField(vtkDataArray* array, vtkPolyData* input, const std::string& name) {
  const std::string what = "point array '" + name + "'";
  if (array->GetNumberOfComponents() != 1)
    throw core::InvalidArgument(what + " has " + std::to_string(array->GetNumberOfComponents()) +
                                " components; a scalar field is needed");
  if (array->GetNumberOfTuples() != input->GetNumberOfPoints())
    throw core::InvalidArgument(what + " has " + std::to_string(array->GetNumberOfTuples()) +
                                " values for " + std::to_string(input->GetNumberOfPoints()) +
                                " points (select a point array)");
  const int count = static_cast<int>(array->GetNumberOfTuples());
  std::vector<float> values(static_cast<size_t>(count));
  for (vtkIdType i = 0; i < count; ++i)
    values[static_cast<size_t>(i)] = static_cast<float>(array->GetComponent(i, 0));
  return core::normalizeImposedField(std::move(values), count, what);
}

}  // namespace

ChosenState chooseState(vtkAlgorithm* filter, vtkDataArray* selected, vtkPolyData* input,
                        const std::string& field, core::FieldStage stage, StateCache& cache) {
  if (field.empty()) selected = nullptr;
  const std::string name = field.empty() ? "" : selectedName(filter, selected);
  const bool ownName = name.empty() || name == field;
  vtkMeshWireFieldState* upstream = vtkMeshWireFieldState::Find(input);
  if (upstream && ownName) {
    cache.state = upstream->State;
    cache.own = false;
    return {cache.state, upstream->Options};
  }
  if (!field.empty() && !selected && !ownName)
    throw core::InvalidArgument("the input has no point array '" + name + "'");
  // Read before anything is built or changed, so a bad array leaves the cache as it was.
  std::vector<float> imposed = selected ? readField(selected, input, name) : std::vector<float>{};
  const GeometryKey key = geometryKey(input);
  if (!(cache.state && cache.own && cache.state->key() == key)) {
    cache.state.reset();  // release the old mesh before building the new one
    cache.state = std::make_shared<MeshState>(toCoreMesh(input), key);
    cache.own = true;
    ++cache.builds;
  }
  if (!field.empty()) cache.state->imposeField(stage, std::move(imposed));
  return {cache.state, upstream ? upstream->Options : core::FieldOptions{}};
}

}  // namespace meshwire::vtk
