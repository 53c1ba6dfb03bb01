// SPDX-License-Identifier: BSD-3-Clause
// Shared by the example programs: checked numbers of the command line, writing the report,
// and a progress printer.
#ifndef CurviFlowExampleIO_h
#define CurviFlowExampleIO_h

#include "CurviFlowSafeFile.h"

#include "vtkCommand.h"
#include "vtkNew.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>

namespace cfexample
{
/// Numbers of the command line, checked: the first that is not one is recorded in Error.
struct NumberParser
{
  std::string Error;

  double Real(const std::string& option, const char* text)
  {
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    if (end == text || *end != '\0' || !std::isfinite(v))
    {
      this->Fail(option, text, "a finite number");
      return 0.0;
    }
    return v;
  }

  int Integer(const std::string& option, const char* text)
  {
    char* end = nullptr;
    const long v = std::strtol(text, &end, 10);
    if (end == text || *end != '\0' || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max())
    {
      this->Fail(option, text, "an integer");
      return 0;
    }
    return int(v);
  }

  void Fail(const std::string& option, const char* text, const char* what)
  {
    if (this->Error.empty())
    {
      this->Error = option + " needs " + what + ", not '" + text + "'";
    }
  }
};

/// The value of the option at argv[i] (argv[++i]); prints @p usage and exits with 2 when the
/// command line ends first.
inline const char* NextArgument(int& i, int argc, char* argv[], void (*usage)())
{
  if (i + 1 >= argc)
  {
    usage();
    std::exit(2);
  }
  return argv[++i];
}

/**
 * Writes the report @p text to the file @p path, then prints it on stdout: its "wrote:" line
 * only when the file was written. False (the text up to that line printed, and a message on
 * stderr) when it could not be.
 */
inline bool WriteReport(const std::string& text, const std::string& path)
{
  SafeFile out(path);
  std::ofstream file(out.Partial());
  file << text;
  file.close();
  if (!out.Commit(!file.fail()))
  {
    std::cout << text.substr(0, text.rfind("wrote:"));
    std::cerr << "cannot write " << path << "\n";
    return false;
  }
  std::cout << text;
  return true;
}

/// Prints "<class>: N%" on stderr every 10 %, for any algorithm's ProgressEvent.
class ProgressPrinter : public vtkCommand
{
public:
  static ProgressPrinter* New() { return new ProgressPrinter; }
  void Execute(vtkObject* caller, unsigned long, void* data) override
  {
    const int pct = int(100.0 * *static_cast<double*>(data));
    if (pct >= this->Next || pct == 100)
    {
      std::cerr << "\r" << caller->GetClassName() << ": " << pct << "%   " << std::flush;
      this->Next = pct + 10;
      if (pct == 100)
      {
        std::cerr << "\n";
        this->Next = 0;
      }
    }
  }

private:
  int Next = 0;
};
} // namespace cfexample

#endif
