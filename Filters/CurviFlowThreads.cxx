// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowThreads.h"

#include "vtkSMP.h" // for VTK_SMP_ENABLE_*
#include "vtkSMPTools.h"

#include <cstdlib>
#include <cstring>
#include <mutex>

namespace curviflow
{

std::string UseThreadedSMPBackend()
{
  static std::once_flag once;
  std::call_once(once,
    []
    {
      const char* asked = std::getenv("VTK_SMP_BACKEND_IN_USE");
      if ((asked && *asked) || std::strcmp(vtkSMPTools::GetBackend(), "Sequential") != 0)
        return;
      // (Only the backends this VTK was built with: SetBackend warns about the others.)
#if defined(VTK_SMP_ENABLE_STDTHREAD) && VTK_SMP_ENABLE_STDTHREAD
      if (vtkSMPTools::SetBackend("STDThread"))
        return;
#endif
#if defined(VTK_SMP_ENABLE_TBB) && VTK_SMP_ENABLE_TBB
      if (vtkSMPTools::SetBackend("TBB"))
        return;
#endif
#if defined(VTK_SMP_ENABLE_OPENMP) && VTK_SMP_ENABLE_OPENMP
      vtkSMPTools::SetBackend("OpenMP");
#endif
    });
  return vtkSMPTools::GetBackend();
}

} // namespace curviflow
