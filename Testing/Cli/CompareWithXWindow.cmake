# The same unmodified program (a python3-vtk9 script, or a C++ program built against VTK alone)
# rendered twice: headless through the VTK_AUTOLOAD_PATH plugin (DISPLAY unset), and by VTK's own
# X window under Xvfb without the plugin; the two images must agree to an RMSE of 0.01 (shadekit
# compare), and the first must come from ShadeKit's window and print nothing to stderr (a clean
# exit: no VTK error or warning, no driver noise). PROGRAM is a ;-list, the image path its last
# argument.
#   cmake -DPROGRAM=... -DAUTOLOAD=... -DXVFB_RUN=... -DSHADEKIT=... -DOUT=... -DNAME=... -P this
cmake_minimum_required(VERSION 3.20)
execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY "VTK_AUTOLOAD_PATH=${AUTOLOAD}"
    ${PROGRAM} "${OUT}/${NAME}-headless.png"
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT status EQUAL 0 OR NOT out MATCHES "^vtkShadeKitEGLRenderWindow rendered")
  message(FATAL_ERROR "headless run: status ${status}\n${out}\n${err}")
endif ()
if (NOT err STREQUAL "")
  message(FATAL_ERROR "the headless run printed to stderr:\n${err}")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=VTK_AUTOLOAD_PATH
    "${XVFB_RUN}" -a ${PROGRAM} "${OUT}/${NAME}-x.png"
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT status EQUAL 0 OR NOT out MATCHES "^vtkXOpenGLRenderWindow rendered")
  message(FATAL_ERROR "X run: status ${status}\n${out}\n${err}")
endif ()
execute_process(COMMAND "${SHADEKIT}" compare "${OUT}/${NAME}-headless.png" "${OUT}/${NAME}-x.png" --threshold 0.01
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}")
if (NOT status EQUAL 0)
  message(FATAL_ERROR "the headless and X images differ by more than an RMSE of 0.01:\n${out}\n${err}")
endif ()
