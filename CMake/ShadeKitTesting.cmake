# Helpers for ShadeKit's tests. Every test runs headless: DISPLAY is removed from its environment
# (unless the test sets one itself), so vtkRenderWindow::New() gives the EGL window.
find_package(GTest REQUIRED)
include(GoogleTest)

set(SHADEKIT_DATA_DIR "${PROJECT_SOURCE_DIR}/Data")
# Image tests leave their failures in Testing/Temporary; unit tests keep their scratch files apart.
set(SHADEKIT_TEST_TEMP_DIR "${PROJECT_BINARY_DIR}/Testing/Temporary")
set(SHADEKIT_UNIT_TEMP_DIR "${PROJECT_BINARY_DIR}/Testing/Temporary/unit")
file(MAKE_DIRECTORY "${SHADEKIT_UNIT_TEMP_DIR}")

# What VTK 9.1 prints for its errors and warnings (through vtkLogger as "ERR|" and "WARN|" lines,
# or as "ERROR: In" and "Warning: In" without it), and Python for an exception: tests of programs
# that must run cleanly fail on any of it.
set(SHADEKIT_VTK_DIAGNOSTICS "ERR\\||WARN\\||ERROR: In |Warning: In |Generic Warning|Generic Error|Traceback")

# The sanitizer runtime's options in the sanitizer and fuzz builds, for every test: ctest sets
# them in its own environment when it loads the tests (an option already in the environment is
# kept), and a test that needs more appends to these.
# intercept_tls_get_addr=0: up to GCC 13 and LLVM 16 the runtime's __tls_get_addr interceptor takes
# a dynamic-TLS block that happens to start 0x10 bytes past a page boundary for glibc 2.18's header
# and reads a bogus range from it; LeakSanitizer's tracer then dies on it ("Tracer caught signal
# 11"), at random, in any multithreaded test. Dynamic TLS is malloc'd, so leaks are still found.
# The suppressions are leaks of libraries, not of ShadeKit (each explained in the file).
set(SHADEKIT_ASAN_OPTIONS "intercept_tls_get_addr=0")
set(SHADEKIT_LSAN_OPTIONS "suppressions=${PROJECT_SOURCE_DIR}/Testing/Support/lsan.supp:print_suppressions=0")
if (SHADEKIT_SANITIZE OR SHADEKIT_FUZZ)
  file(CONFIGURE OUTPUT "${PROJECT_BINARY_DIR}/ShadeKitSanitizerEnvironment.cmake" CONTENT [[
if (NOT DEFINED ENV{ASAN_OPTIONS})
  set(ENV{ASAN_OPTIONS} "@SHADEKIT_ASAN_OPTIONS@")
endif ()
if (NOT DEFINED ENV{LSAN_OPTIONS})
  set(ENV{LSAN_OPTIONS} "@SHADEKIT_LSAN_OPTIONS@")
endif ()
]] @ONLY)
  set_property(DIRECTORY "${PROJECT_SOURCE_DIR}" APPEND PROPERTY TEST_INCLUDE_FILES
    "${PROJECT_BINARY_DIR}/ShadeKitSanitizerEnvironment.cmake")
endif ()

# shadekit_add_gtest(<name> SOURCES ... LIBRARIES ... [AUTOINIT modules...] [ENV_ONLY suites...]
#                    [PROPERTIES name value ...]):
# one executable, one ctest per TEST(), each with the given test PROPERTIES. ENV_ONLY suites need
# an environment that only their own add_test() sets up (see shadekit_add_env_test), so discovery
# leaves them out.
function (shadekit_add_gtest name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBRARIES;AUTOINIT;ENV_ONLY;PROPERTIES")
  set(filter "*")
  if (arg_ENV_ONLY)
    list(TRANSFORM arg_ENV_ONLY APPEND ".*")
    list(JOIN arg_ENV_ONLY ":" excluded)
    set(filter "*:-${excluded}")
  endif ()
  add_executable("${name}" ${arg_SOURCES})
  target_link_libraries("${name}" PRIVATE ${arg_LIBRARIES} GTest::gtest GTest::gtest_main)
  target_compile_options("${name}" PRIVATE ${SHADEKIT_WARNING_FLAGS})
  # The tests' own code is compiled for the compiler's time, not for speed: -O1 (-O0 in the
  # sanitizer build, still instrumented), which saves a quarter of each test file's compile time;
  # the code under test keeps the build's own optimisation.
  if (SHADEKIT_SANITIZE)
    target_compile_options("${name}" PRIVATE -O0)
  elseif (CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options("${name}" PRIVATE -O1)
  endif ()
  target_include_directories("${name}" PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")
  target_compile_definitions("${name}" PRIVATE
    SHADEKIT_DATA_DIR="${SHADEKIT_DATA_DIR}" SHADEKIT_TEST_TEMP_DIR="${SHADEKIT_UNIT_TEMP_DIR}")
  if (arg_AUTOINIT)
    vtk_module_autoinit(TARGETS "${name}" MODULES ${arg_AUTOINIT})
  endif ()
  gtest_discover_tests("${name}"
    TEST_PREFIX "${name}."
    TEST_FILTER "${filter}"
    PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:" LABELS unit ${arg_PROPERTIES}
    DISCOVERY_TIMEOUT 60)
endfunction ()

# shadekit_add_env_test(<test name> <executable> <gtest filter> ENVIRONMENT ... MODIFY ...):
# runs some of an executable's tests in one environment. A test that skips fails here: these
# suites skip only when run without the environment they check.
function (shadekit_add_env_test name executable filter)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "" "ENVIRONMENT;MODIFY")
  add_test(NAME "${name}" COMMAND "${executable}" "--gtest_filter=${filter}")
  set_tests_properties("${name}" PROPERTIES
    ENVIRONMENT "${arg_ENVIRONMENT}"
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:;${arg_MODIFY}"
    FAIL_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
    LABELS unit)
endfunction ()
