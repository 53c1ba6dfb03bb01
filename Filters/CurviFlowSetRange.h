// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurviFlowSetRange.h
 * @brief Setters that refuse a value out of range: the value stays, and an error names the
 * setting (its setter's name and the label a ParaView user sees), the value and the range.
 *
 * vtkSetClampMacro turns a wrong value silently into another one (a sampling factor of -3
 * into 0, a million steps into the maximum); these macros tell the caller instead, so that a
 * Python script or a ParaView property that asks for the impossible learns why nothing changed.
 * NaN is out of every range.
 */
#ifndef CurviFlowSetRange_h
#define CurviFlowSetRange_h

#include <sstream>
#include <string>

namespace curviflow
{
/// "NAME (LABEL) VALUE is out of range [LO, HI]: refused, it stays CURRENT".
template <typename T, typename L, typename H>
std::string OutOfRange(
  const char* name, const char* label, const T& value, L lo, H hi, const T& current)
{
  std::ostringstream s;
  s << name;
  if (label && *label)
  {
    s << " (" << label << ")";
  }
  s << " " << value << " is out of range [" << lo << ", " << hi << "]: refused, it stays "
    << current;
  return s.str();
}

/// True when every one of @p n values lies in [lo, hi] (false for NaN).
template <typename T, typename L, typename H>
bool InRange(const T* values, int n, L lo, H hi)
{
  for (int i = 0; i < n; ++i)
  {
    if (!(values[i] >= static_cast<T>(lo) && values[i] <= static_cast<T>(hi)))
    {
      return false;
    }
  }
  return true;
}

/// "(a, b, c)" for the messages of three-component settings.
template <typename T>
std::string Triple(const T* v)
{
  std::ostringstream s;
  s << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return s.str();
}
} // namespace curviflow

/// Set##name(type): the value when within [lo, hi], else an error and no change.
#define curviflowSetRangeMacro(name, type, lo, hi, label)                                          \
  virtual void Set##name(type _arg)                                                                \
  {                                                                                                \
    if (!curviflow::InRange(&_arg, 1, lo, hi))                                                     \
    {                                                                                              \
      vtkErrorMacro(<< curviflow::OutOfRange(#name, label, _arg, lo, hi, this->name));             \
      return;                                                                                      \
    }                                                                                              \
    if (this->name != _arg)                                                                        \
    {                                                                                              \
      this->name = _arg;                                                                           \
      this->Modified();                                                                            \
    }                                                                                              \
  }

/// Set##name(type, type, type) and Set##name(const type[3]): every component within [lo, hi],
/// else an error and no change.
#define curviflowSetVector3RangeMacro(name, type, lo, hi, label)                                   \
  virtual void Set##name(type _arg1, type _arg2, type _arg3)                                       \
  {                                                                                                \
    const type _args[3] = { _arg1, _arg2, _arg3 };                                                 \
    if (!curviflow::InRange(_args, 3, lo, hi))                                                     \
    {                                                                                              \
      vtkErrorMacro(<< curviflow::OutOfRange(#name, label, curviflow::Triple(_args), lo, hi,       \
                      curviflow::Triple(this->name)));                                             \
      return;                                                                                      \
    }                                                                                              \
    if (this->name[0] != _arg1 || this->name[1] != _arg2 || this->name[2] != _arg3)                \
    {                                                                                              \
      this->name[0] = _arg1;                                                                       \
      this->name[1] = _arg2;                                                                       \
      this->name[2] = _arg3;                                                                       \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  virtual void Set##name(const type _arg[3])                                                       \
  {                                                                                                \
    this->Set##name(_arg[0], _arg[1], _arg[2]);                                                    \
  }

#endif
