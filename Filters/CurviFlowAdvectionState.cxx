// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowAdvectionState.h"

#include "vtkDataObject.h"
#include "vtkInformationVector.h"

#include <utility>

namespace curviflow
{

AdvectionState::Stamps AdvectionState::StampsOf(vtkInformationVector** inputVector, int ports)
{
  Stamps stamps;
  for (int p = 0; p < ports && p < Ports; ++p)
  {
    vtkDataObject* d = inputVector[p]->GetNumberOfInformationObjects() > 0
      ? vtkDataObject::GetData(inputVector[p], 0)
      : nullptr;
    stamps[p].Object = d;
    stamps[p].Time = d ? d->GetMTime() : 0;
  }
  return stamps;
}

void AdvectionState::Clear()
{
  this->Valid = false;
  this->Steps = 0;
  this->Values.clear();
  this->Points.clear();
}

bool AdvectionState::CanContinue(const Stamps& inputs, int steps) const
{
  return this->Valid && this->Steps <= steps && this->Inputs == inputs;
}

void AdvectionState::Keep(const Stamps& inputs, int steps, std::vector<std::vector<float>> values)
{
  this->Valid = true;
  this->Steps = steps;
  this->Inputs = inputs;
  this->Values = std::move(values);
}

const std::vector<float>* AdvectionState::Block(std::size_t b) const
{
  return this->Valid && b < this->Values.size() ? &this->Values[b] : nullptr;
}

DeparturePoints& AdvectionState::Departures(std::size_t b)
{
  if (b >= this->Points.size())
  {
    this->Points.resize(b + 1);
  }
  return this->Points[b];
}

} // namespace curviflow
