// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowXMLWriting.h
 * @brief The one XML writer setting every CurviFlow program and test uses.
 */
#ifndef CurviFlowXMLWriting_h
#define CurviFlowXMLWriting_h

#include "vtkXMLWriter.h"

namespace curviflow
{
/**
 * Inline binary data instead of VTK's default appended data: Debian's ParaView 5.11 (its
 * VTK 9.2) cannot read XML files with appended data, and what we write must open there.
 */
inline void UseReadableDataMode(vtkXMLWriter* writer)
{
  writer->SetDataModeToBinary();
}
} // namespace curviflow

#endif
