// Which field cache a MeshWire filter works on, honouring the input array the user selected
// with SetInputArrayToProcess (paper 3.2-3.3's AC and BAC read from a user's own pipeline).
#pragma once

#include <memory>
#include <string>

#include "core/fields/field_options.h"
#include "core/fields/mesh_fields.h"
#include "vtkfilters/mesh_state.h"

class vtkAlgorithm;
class vtkDataArray;
class vtkPolyData;

namespace meshwire::vtk {

// A filter's own cache: the shared upstream state it used last, or one it built (`own`).
struct StateCache {
  std::shared_ptr<MeshState> state;
  bool own = false;
  int builds = 0;  // core meshes built from the input (tests of the caching)
};

struct ChosenState {
  std::shared_ptr<MeshState> state;
  core::FieldOptions options;  // the upstream chain's options (defaults without one)
};

// The state for `input`. `field` is the array this filter reads, MeshWire's own name for it
// ("AC" for the blur, "BAC" for the costs; empty: the filter reads no array) and `stage` the
// stage that array stands for. `selected` is the filter's input array 0 on this input
// (GetInputArrayToProcess; null if the input lacks it), selected by name or attribute:
// - MeshWire's own array with an upstream MeshWire state: that shared state, as is;
// - any array the input has, otherwise: a state of this filter's own with the array imposed
//   in place of the stage (normalizeImposedField: |x| / max |x|), never the shared one;
// - MeshWire's own name but no such array and no upstream: computed from the geometry;
// - another name the input lacks: InvalidArgument naming the array.
ChosenState chooseState(vtkAlgorithm* filter, vtkDataArray* selected, vtkPolyData* input,
                        const std::string& field, core::FieldStage stage, StateCache& cache);

}  // namespace meshwire::vtk
