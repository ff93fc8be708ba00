cmake_minimum_required(VERSION 3.16)
# Installs ShadeKit into a scratch prefix, then builds and runs Examples/HeadlessSphere against
# that install only (the build tree is not on its search path).
file(REMOVE_RECURSE "${PREFIX}" "${EXAMPLE_BUILD}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
  RESULT_VARIABLE status OUTPUT_QUIET)
if (NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${status})")
endif ()
foreach (file "${PREFIX}/${LIBDIR}/cmake/ShadeKit/ShadeKitConfig.cmake"
    "${PREFIX}/include/shadekit/vtkShadeKitEGLRenderWindow.h" "${PREFIX}/bin/shadekit")
  if (NOT EXISTS "${file}")
    message(FATAL_ERROR "not installed: ${file}")
  endif ()
endforeach ()
execute_process(COMMAND "${CTEST}" --build-and-test "${EXAMPLE}" "${EXAMPLE_BUILD}"
    --build-generator "${GENERATOR}"
    --build-options "-DShadeKit_DIR=${PREFIX}/${LIBDIR}/cmake/ShadeKit" ${EXTRA_OPTIONS}
    --test-command HeadlessSphere "${EXAMPLE_BUILD}/sphere.png"
  RESULT_VARIABLE status)
if (NOT status EQUAL 0)
  message(FATAL_ERROR "the example did not build or run against the installed ShadeKit (${status})")
endif ()
# The installed command-line tool finds its libraries through its RPATH.
execute_process(COMMAND "${PREFIX}/bin/shadekit" info RESULT_VARIABLE status OUTPUT_VARIABLE out)
if (NOT status EQUAL 0 OR NOT out MATCHES "window_class vtkShadeKitEGLRenderWindow")
  message(FATAL_ERROR "installed shadekit info failed (${status}):\n${out}")
endif ()
# The installed plugin: `shadekit info --env` names its installed folder, and with that folder in
# VTK_AUTOLOAD_PATH a program built against VTK alone renders headless, with ShadeKit's mapper
# when asked (the plugin finds the installed libraries through its RPATH).
set(folder "${PREFIX}/${LIBDIR}/shadekit/vtk-autoload")
execute_process(COMMAND "${PREFIX}/bin/shadekit" info --env RESULT_VARIABLE status OUTPUT_VARIABLE out)
if (NOT status EQUAL 0 OR NOT out MATCHES "^export VTK_AUTOLOAD_PATH=${folder}\n")
  message(FATAL_ERROR "installed shadekit info --env (${status}) does not name ${folder}:\n${out}")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY "VTK_AUTOLOAD_PATH=${folder}"
    SHADEKIT_SHADING_MAPPER=1 "${PLAIN_PROGRAM}"
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT status EQUAL 0 OR NOT out MATCHES "^vtkShadeKitEGLRenderWindow rendered \\(mapper vtkShadeKitPolyDataMapper\\)")
  message(FATAL_ERROR "the installed plugin did not take effect (${status}):\n${out}\n${err}")
endif ()
