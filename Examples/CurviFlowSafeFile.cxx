// SPDX-License-Identifier: BSD-3-Clause
#include "CurviFlowSafeFile.h"

#include <vtksys/SystemTools.hxx>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace cfexample
{
namespace
{
/// The temporary files under way, for the signal handlers (fixed storage: a handler may only
/// call async-signal-safe functions, so it reads these arrays and calls unlink).
constexpr int MaximumOpen = 16;
constexpr std::size_t MaximumPath = 4096;
char OpenPaths[MaximumOpen][MaximumPath];
volatile std::sig_atomic_t OpenUsed[MaximumOpen];

extern "C" void OnInterrupt(int signal)
{
  for (int i = 0; i < MaximumOpen; ++i)
  {
    if (OpenUsed[i])
      unlink(OpenPaths[i]);
  }
  const char* text = signal == SIGINT ? "\ninterrupted (SIGINT): stopped, no partial output left\n"
                                      : "\nterminated (SIGTERM): stopped, no partial output left\n";
  const ssize_t ignored = write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
  _exit(128 + signal);
}

int Register(const std::string& path)
{
  if (path.size() >= MaximumPath)
    return -1;
  for (int i = 0; i < MaximumOpen; ++i)
  {
    if (!OpenUsed[i])
    {
      std::memcpy(OpenPaths[i], path.c_str(), path.size() + 1);
      OpenUsed[i] = 1;
      return i;
    }
  }
  return -1;
}
} // namespace

void HandleInterrupts()
{
  struct sigaction action;
  std::memset(&action, 0, sizeof(action));
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

SafeFile::SafeFile(const std::string& final)
  : Final(final)
{
  const std::string dir = vtksys::SystemTools::GetFilenamePath(final);
  this->PartialName = (dir.empty() ? std::string() : dir + "/") + "." +
    vtksys::SystemTools::GetFilenameName(final) + ".partial-" + std::to_string(getpid());
  this->Slot = Register(this->PartialName);
}

SafeFile::~SafeFile()
{
  if (this->Slot >= 0)
    this->Commit(false);
}

bool SafeFile::Commit(bool complete)
{
  bool ok = false;
  if (complete && vtksys::SystemTools::FileExists(this->PartialName, true))
    ok = std::rename(this->PartialName.c_str(), this->Final.c_str()) == 0;
  if (!ok)
    std::remove(this->PartialName.c_str());
  if (this->Slot >= 0)
    OpenUsed[this->Slot] = 0;
  this->Slot = -1;
  return ok;
}

} // namespace cfexample
