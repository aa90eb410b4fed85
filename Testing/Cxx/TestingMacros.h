#pragma once
// Minimal assertions for CTest executables, in the spirit of Slicer's
// vtkAddonTestingMacros: print where and why, and make the test fail.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <sys/stat.h>

#define FC_CHECK(cond)                                                                 \
  do {                                                                                 \
    if (!(cond)) {                                                                     \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);    \
      return EXIT_FAILURE;                                                             \
    }                                                                                  \
  } while (0)

// |actual - expected| <= tolerance, with both values printed on failure.
#define FC_CHECK_NEAR(actual, expected, tolerance)                                     \
  do {                                                                                 \
    const double fcA = (actual), fcE = (expected), fcT = (tolerance);                  \
    if (!(std::fabs(fcA - fcE) <= fcT)) {                                              \
      std::fprintf(stderr, "%s:%d: %s = %.6g, expected %.6g within %.3g\n", __FILE__,  \
        __LINE__, #actual, fcA, fcE, fcT);                                             \
      return EXIT_FAILURE;                                                             \
    }                                                                                  \
  } while (0)

// Runs statement and passes only if it throws ExceptionType.
#define FC_CHECK_THROWS(statement, ExceptionType)                                      \
  do {                                                                                 \
    bool fcThrown = false;                                                             \
    try { statement; } catch (const ExceptionType& fcError) {                          \
      fcThrown = true;                                                                 \
      std::printf("expected error: %s\n", fcError.what());                             \
    }                                                                                  \
    if (!fcThrown) {                                                                   \
      std::fprintf(stderr, "%s:%d: %s did not throw %s\n", __FILE__, __LINE__,         \
        #statement, #ExceptionType);                                                   \
      return EXIT_FAILURE;                                                             \
    }                                                                                  \
  } while (0)

namespace fctest {
inline std::string SharedDataFile(const char* relativePath)
{
  return std::string(FLOWCENTERLINE_SHARED_DATA_DIR) + "/" + relativePath;
}
inline bool FileExists(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0;
}
inline std::string OutputFile(const char* name)
{
  return std::string(FLOWCENTERLINE_TEST_OUTPUT_DIR) + "/" + name;
}
// The message of the ExceptionType that call() throws, printed; "" when it throws none.
template <class ExceptionType, class Call>
std::string ErrorMessage(const Call& call)
{
  try
  {
    call();
  }
  catch (const ExceptionType& error)
  {
    std::printf("%s\n", error.what());
    return error.what();
  }
  return std::string();
}
// A test's main: test() runs, and an exception it lets out fails the test
// with its message instead of ending the process unexplained.
template <class Test>
int RunReportingExceptions(const Test& test)
{
  try
  {
    return test();
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    return EXIT_FAILURE;
  }
}
inline bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}
} // namespace fctest

// Skips the test (CTest SKIP_RETURN_CODE 77) when real data is absent.
#define FC_REQUIRE_SHARED_DATA(path)                                                   \
  do {                                                                                 \
    if (!fctest::FileExists(path)) {                                                   \
      std::printf("SKIPPED: real data %s is absent (it comes from ../shared/data, "    \
        "beside the repository)\n", (path).c_str());                                   \
      return 77;                                                                       \
    }                                                                                  \
  } while (0)
