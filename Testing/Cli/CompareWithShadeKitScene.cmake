# An unmodified VTK program run with the VTK_AUTOLOAD_PATH plugin and SHADEKIT_SHADING_MAPPER=1
# must draw the same image as `shadekit render` of a scene file describing the same scene (both
# use ShadeKit's mapper, so the program's SetInterpolationToGouraud() means per-vertex lighting),
# to an RMSE of THRESHOLD; and the same program with VTK's own mapper must not (its Gouraud is
# lit per fragment), which shows that the comparison can tell them apart. PROGRAM is a ;-list,
# the image path its last argument.
#   cmake -DPROGRAM=... -DAUTOLOAD=... -DSHADEKIT=... -DSCENE=... -DTHRESHOLD=... -DOUT=... -DNAME=... -P this
cmake_minimum_required(VERSION 3.20)
function (run_program image mapper_option)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY "VTK_AUTOLOAD_PATH=${AUTOLOAD}"
      "SHADEKIT_SHADING_MAPPER=${mapper_option}" ${PROGRAM} "${image}"
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT status EQUAL 0 OR NOT out MATCHES "^vtkShadeKitEGLRenderWindow rendered")
    message(FATAL_ERROR "${PROGRAM} (SHADEKIT_SHADING_MAPPER=${mapper_option}): status ${status}\n${out}\n${err}")
  endif ()
  message(STATUS "SHADEKIT_SHADING_MAPPER=${mapper_option}: ${out}")
endfunction ()
function (compare first second result)
  execute_process(COMMAND "${SHADEKIT}" compare "${first}" "${second}" --threshold "${THRESHOLD}"
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${first} against ${second}:\n${out}${err}")
  set(${result} "${status}" PARENT_SCOPE)
endfunction ()

run_program("${OUT}/${NAME}-shadekit-mapper.png" 1)
run_program("${OUT}/${NAME}-vtk-mapper.png" 0)
execute_process(COMMAND "${SHADEKIT}" render "${SCENE}" --output "${OUT}/${NAME}-scene.png"
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT status EQUAL 0)
  message(FATAL_ERROR "shadekit render ${SCENE}: status ${status}\n${out}\n${err}")
endif ()
compare("${OUT}/${NAME}-shadekit-mapper.png" "${OUT}/${NAME}-scene.png" same)
if (NOT same EQUAL 0)
  message(FATAL_ERROR "with ShadeKit's mapper the program's image differs from the scene's by more than an RMSE of ${THRESHOLD}")
endif ()
compare("${OUT}/${NAME}-vtk-mapper.png" "${OUT}/${NAME}-scene.png" same)
if (same EQUAL 0)
  message(FATAL_ERROR "with VTK's mapper too the image equals the scene's: the comparison cannot tell the two apart")
endif ()
