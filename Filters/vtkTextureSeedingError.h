// SPDX-License-Identifier: BSD-3-Clause
// vtkTextureSeeding's error: the message kept as its LastError (SeedBlock's caller reports it
// as its own error). Private to the two files of vtkTextureSeeding.
#ifndef vtkTextureSeedingError_h
#define vtkTextureSeedingError_h

#include <sstream>

/// An error of this class: kept as LastError (the caller reports it).
#define cfSeedError(x)                                                                             \
  do                                                                                               \
  {                                                                                                \
    std::ostringstream cfMessage;                                                                  \
    cfMessage << x;                                                                                \
    this->LastError = cfMessage.str();                                                             \
  } while (0)

#endif
