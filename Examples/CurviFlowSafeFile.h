// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowSafeFile.h
 * @brief curviflow-render's files are written under a temporary name beside the final one and
 * renamed when complete, so that a final name always holds a whole file: a full disk, a
 * read-only folder or an interrupted run leaves no partial PNG, report or movie that looks
 * complete. SIGINT and SIGTERM remove the temporary files of the writes under way and end the
 * process at once with a message and the exit code 128 + the signal.
 */
#ifndef CurviFlowSafeFile_h
#define CurviFlowSafeFile_h

#include <string>

namespace cfexample
{

/// Installs the SIGINT and SIGTERM handlers (idempotent).
void HandleInterrupts();

/**
 * A write of @p final under a temporary name in the same folder (".NAME.partial-PID"),
 * removed by the signal handlers while it is open. Commit renames it to the final name;
 * a write that is not committed is removed when the object goes.
 */
class SafeFile
{
public:
  explicit SafeFile(const std::string& final);
  ~SafeFile();
  SafeFile(const SafeFile&) = delete;
  SafeFile& operator=(const SafeFile&) = delete;

  /// The name to write to.
  const std::string& Partial() const { return this->PartialName; }
  /// Renames the written file to the final name when @p complete (false when the rename fails
  /// or the file is missing), else removes it.
  bool Commit(bool complete);

private:
  std::string Final, PartialName;
  int Slot = -1;
};

} // namespace cfexample

#endif
