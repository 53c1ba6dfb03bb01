// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowThreads.h
 * @brief CurviFlow's loops (vtkSMPTools) run on threads by default: a VTK whose default SMP
 * backend is the Sequential one (ParaView 5.11's in Debian) is switched to its threaded
 * backend, unless the user chose a backend (VTK_SMP_BACKEND_IN_USE). The thread count stays
 * VTK's: VTK_SMP_MAX_THREADS, else the machine's cores. The pipeline object and the filters
 * call UseThreadedSMPBackend when they are made; programs call it before they report threads.
 */
#ifndef CurviFlowThreads_h
#define CurviFlowThreads_h

#include "CurviFlowFiltersModule.h" // for export macro

#include <string>

namespace curviflow
{

/**
 * Switches vtkSMPTools from the Sequential backend to a threaded one (STDThread, else TBB,
 * else OpenMP, whichever this VTK has) when the Sequential one is in use, no backend was
 * asked for in VTK_SMP_BACKEND_IN_USE and the process has not chosen one (a backend set by
 * vtkSMPTools::SetBackend before the first call is kept). Once per process; not thread-safe
 * (as vtkSMPTools::SetBackend): call it outside parallel loops. Returns the backend in use.
 */
CURVIFLOWFILTERS_EXPORT std::string UseThreadedSMPBackend();

} // namespace curviflow

#endif
