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

# shadekit_add_gtest(<name> SOURCES ... LIBRARIES ... [AUTOINIT modules...] [ENV_ONLY suites...]
#                    [LSAN_WITHOUT_TLS] [PROPERTIES name value ...]):
# one executable, one ctest per TEST(), each with the given test PROPERTIES (one variable at most
# in an ENVIRONMENT there, and none with LSAN_WITHOUT_TLS, which sets its own). ENV_ONLY suites need an environment that only their own
# add_test() sets up (see shadekit_add_env_test), so discovery leaves them out.
# LSAN_WITHOUT_TLS, in the sanitizer build: LeakSanitizer does not scan thread-local storage
# for this executable. GCC 12's LeakSanitizer crashes ("Tracer caught signal 11") on a dynamic-
# TLS range it reads as 0xfa5-0x18000020a7 in the fixed-function test (which makes a
# compatibility-profile EGL context of its own beside VTK's), when ctest runs it; leaks are
# still reported, less one of glibc's own (Testing/Support/lsan.supp).
function (shadekit_add_gtest name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "LSAN_WITHOUT_TLS" "" "SOURCES;LIBRARIES;AUTOINIT;ENV_ONLY;PROPERTIES")
  set(environment "")
  if (arg_LSAN_WITHOUT_TLS AND SHADEKIT_SANITIZE)
    set(environment ENVIRONMENT "LSAN_OPTIONS=use_tls=0:print_suppressions=0:suppressions=${PROJECT_SOURCE_DIR}/Testing/Support/lsan.supp")
  endif ()
  set(filter "*")
  if (arg_ENV_ONLY)
    list(TRANSFORM arg_ENV_ONLY APPEND ".*")
    list(JOIN arg_ENV_ONLY ":" excluded)
    set(filter "*:-${excluded}")
  endif ()
  add_executable("${name}" ${arg_SOURCES})
  target_link_libraries("${name}" PRIVATE ${arg_LIBRARIES} GTest::gtest GTest::gtest_main)
  target_compile_options("${name}" PRIVATE ${SHADEKIT_WARNING_FLAGS})
  target_include_directories("${name}" PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")
  target_compile_definitions("${name}" PRIVATE
    SHADEKIT_DATA_DIR="${SHADEKIT_DATA_DIR}" SHADEKIT_TEST_TEMP_DIR="${SHADEKIT_UNIT_TEMP_DIR}")
  if (arg_AUTOINIT)
    vtk_module_autoinit(TARGETS "${name}" MODULES ${arg_AUTOINIT})
  endif ()
  gtest_discover_tests("${name}"
    TEST_PREFIX "${name}."
    TEST_FILTER "${filter}"
    PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:" LABELS unit ${environment} ${arg_PROPERTIES}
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
