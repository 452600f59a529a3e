// Error: the two check levels of the DEM engine (after MFEM's general/error.hpp, MFEM_VERIFY and
// MFEM_ASSERT). The design rule (style.md §5 rule 4): input is checked once, where it is read (the
// harness's scene reader); the engine asserts what the reader guarantees and verifies only what no
// reader checks. Run-time states (NaN, overlap beyond the limit) are dem::InstabilityError.
//
//   DEM_VERIFY(cond, msg)  always on. If cond is false, throws std::invalid_argument whose what() is
//                          msg (callers that take scenes treat it as bad input, exit code 2).
//   DEM_ASSERT(cond, msg)  debug builds only: compiled out when NDEBUG is defined (Release), neither
//                          cond nor msg is evaluated then. If cond is false, prints
//                          "file:line: DEM_ASSERT(cond) failed: msg" to stderr and calls std::abort().
// msg is a stream expression: DEM_VERIFY(n > 0, "particle " << i << " has no radius").
#pragma once

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>

#define DEM_VERIFY(cond, msg)                                                                                \
  do {                                                                                                       \
    if (!(cond)) {                                                                                           \
      std::ostringstream demVerifyMessage_;                                                                  \
      demVerifyMessage_ << msg;                                                                              \
      throw std::invalid_argument(demVerifyMessage_.str());                                                  \
    }                                                                                                        \
  } while (false)

#ifdef NDEBUG
#define DEM_ASSERT(cond, msg) static_cast<void>(sizeof(!(cond)))
#else
#define DEM_ASSERT(cond, msg)                                                                                \
  do {                                                                                                       \
    if (!(cond)) {                                                                                           \
      std::cerr << __FILE__ << ":" << __LINE__ << ": DEM_ASSERT(" #cond ") failed: " << msg << std::endl;    \
      std::abort();                                                                                          \
    }                                                                                                        \
  } while (false)
#endif
