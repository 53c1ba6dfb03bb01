// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowAdvectionState.h
 * @brief The texture a PROPERTY-mode run of vtkTextureAdvection ends in, kept so that a later
 * run on the same inputs with the same settings, asking only for more steps, continues from
 * it instead of starting over (an animation on the CPU pays only its new steps).
 *
 * Contract: the state holds the values after the last step in the form the steps work on (a
 * level set's distances; a multi-block's extended layouts with their ghosts), the number of
 * steps they show, and a stamp of the inputs (each port's data object and its modification
 * time). The filter clears it whenever a setting other than the number of steps changes, so a
 * continued run gives the texture a run of that many steps from the start gives, bit for bit.
 * It also holds each block's departure points (DeparturePoints) for the runs it continues;
 * Clear forgets them too.
 */
#ifndef CurviFlowAdvectionState_h
#define CurviFlowAdvectionState_h

#include "TextureAdvectionKernel.h" // for DeparturePoints
#include "vtkType.h"                // for vtkMTimeType

#include <array>
#include <cstddef>
#include <vector>

class vtkInformationVector;

namespace curviflow
{

class AdvectionState
{
public:
  /// One input port's data object (compared, not referenced) and its modification time.
  struct InputStamp
  {
    const void* Object = nullptr;
    vtkMTimeType Time = 0;
    bool operator==(const InputStamp& o) const { return Object == o.Object && Time == o.Time; }
  };
  static constexpr int Ports = 4;
  using Stamps = std::array<InputStamp, Ports>;

  /// The stamps of the filter's first @p ports input ports (empty ports: null).
  static Stamps StampsOf(vtkInformationVector** inputVector, int ports);

  /// Forget the kept texture.
  void Clear();
  /// Whether a texture of these inputs is kept, showing no more than @p steps steps.
  bool CanContinue(const Stamps& inputs, int steps) const;
  /// Keep @p values (per block; one for an image), which show @p steps steps of @p inputs.
  void Keep(const Stamps& inputs, int steps, std::vector<std::vector<float>> values);
  /// Steps the kept texture shows (0 when none is kept).
  int GetSteps() const { return this->Valid ? this->Steps : 0; }
  /// Block @p b's kept values (nullptr when none is kept for it).
  const std::vector<float>* Block(std::size_t b) const;
  /// Block @p b's departure points (empty until a run traces them).
  DeparturePoints& Departures(std::size_t b);

private:
  bool Valid = false;
  int Steps = 0;
  Stamps Inputs;
  std::vector<std::vector<float>> Values;
  std::vector<DeparturePoints> Points;
};

} // namespace curviflow

#endif
