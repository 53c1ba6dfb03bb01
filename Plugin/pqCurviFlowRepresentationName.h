// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pqCurviFlowRepresentationName.h
 * @brief The representation's name in ParaView's Representation menu
 * (CurviFlowRepresentation.xml's RepresentationType text), for the GUI components.
 */
#ifndef pqCurviFlowRepresentationName_h
#define pqCurviFlowRepresentationName_h

namespace curviflow
{
constexpr const char* ParaViewRepresentationName = "Curvilinear Texture Advection";
}

#endif
