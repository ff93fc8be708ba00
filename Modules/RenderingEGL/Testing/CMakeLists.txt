# What real applications do with a window (viewports, text, scalar bars, depth peeling, volume
# ray casting, FXAA, multisampling, tiled and large screenshots, resizing, an interactor, many
# windows), headless. The program is linked against VTK alone and gets ShadeKit's window from the
# VTK_AUTOLOAD_PATH plugin, as an unmodified application does; any VTK error or warning it prints
# fails the test, so a clean exit is part of it.
shadekit_add_gtest(ShadeKitRealApplicationTests
  SOURCES TestRealApplications.cxx
  LIBRARIES VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingUI
    VTK::RenderingFreeType VTK::RenderingAnnotation VTK::RenderingVolume VTK::RenderingVolumeOpenGL2
    VTK::CommonColor VTK::InteractionStyle
  AUTOINIT VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingUI VTK::RenderingVolumeOpenGL2
    VTK::InteractionStyle
  PROPERTIES ENVIRONMENT "VTK_AUTOLOAD_PATH=${SHADEKIT_AUTOLOAD_DIR}"
    FAIL_REGULAR_EXPRESSION "${SHADEKIT_VTK_DIAGNOSTICS}")
add_dependencies(ShadeKitRealApplicationTests ShadeKitAutoload)
# All of it again with the plugin's other option, ShadeKit's mapper in place of VTK's.
add_test(NAME ShadeKitRealApplicationTests.WithShadingMapper COMMAND ShadeKitRealApplicationTests)
set_tests_properties(ShadeKitRealApplicationTests.WithShadingMapper PROPERTIES
  ENVIRONMENT "VTK_AUTOLOAD_PATH=${SHADEKIT_AUTOLOAD_DIR};SHADEKIT_SHADING_MAPPER=1"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:" FAIL_REGULAR_EXPRESSION "${SHADEKIT_VTK_DIAGNOSTICS}" LABELS unit)

shadekit_add_gtest(ShadeKitRenderingEGLTests
  SOURCES TestHeadlessEGLRenderWindow.cxx
  LIBRARIES ShadeKit::RenderingEGL VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2
  AUTOINIT ShadeKit::RenderingEGL VTK::RenderingOpenGL2
  ENV_ONLY FactorySelection ContextFailure PlatformChoice)

# Which class vtkRenderWindow::New() gives, for each environment the README documents. Each case
# is its own process, since the environment is read when a window is created.
function (shadekit_factory_case name expected)
  shadekit_add_env_test("ShadeKitRenderingEGL.Factory.${name}" ShadeKitRenderingEGLTests
    FactorySelection.ReturnsExpectedClass
    ENVIRONMENT "SHADEKIT_EXPECT_WINDOW=${expected}" MODIFY ${ARGN})
endfunction ()
shadekit_factory_case(NoDisplay vtkShadeKitEGLRenderWindow "VTK_DEFAULT_OPENGL_WINDOW=unset:")
shadekit_factory_case(EmptyDisplay vtkShadeKitEGLRenderWindow
  "DISPLAY=set:" "VTK_DEFAULT_OPENGL_WINDOW=unset:")
shadekit_factory_case(DisplaySet vtkXOpenGLRenderWindow
  "DISPLAY=set::99" "VTK_DEFAULT_OPENGL_WINDOW=unset:")
shadekit_factory_case(DisplaySetAskEGL vtkShadeKitEGLRenderWindow
  "DISPLAY=set::99" "VTK_DEFAULT_OPENGL_WINDOW=set:vtkEGLRenderWindow")
shadekit_factory_case(DisplaySetAskHeadless vtkShadeKitEGLRenderWindow
  "DISPLAY=set::99" "VTK_DEFAULT_OPENGL_WINDOW=set:vtkShadeKitEGLRenderWindow")
shadekit_factory_case(NoDisplayForceX vtkXOpenGLRenderWindow
  "VTK_DEFAULT_OPENGL_WINDOW=set:vtkXOpenGLRenderWindow")
shadekit_factory_case(NoDisplayUnknownName vtkShadeKitEGLRenderWindow
  "VTK_DEFAULT_OPENGL_WINDOW=set:vtkNoSuchWindow")

# No EGL vendor at all (glvnd finds no driver): one clear error, no crash, nothing rendered.
shadekit_add_env_test(ShadeKitRenderingEGL.NoContext ShadeKitRenderingEGLTests ContextFailure.*
  ENVIRONMENT "SHADEKIT_EXPECT_NO_CONTEXT=1" "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json")

# Each platform on its own, where this machine has it (Mesa: device and surfaceless).
foreach (platform device surfaceless)
  shadekit_add_env_test("ShadeKitRenderingEGL.Platform.${platform}" ShadeKitRenderingEGLTests
    PlatformChoice.* ENVIRONMENT "SHADEKIT_EGL_PLATFORM=${platform}")
endforeach ()

# An unmodified VTK program (no ShadeKit header, no ShadeKit call) gets the EGL window in two ways:
#  - autoinit: ShadeKit::RenderingEGL listed with the VTK modules it links and initialises, as every
#    VTK program's CMake does for VTK::RenderingOpenGL2;
#  - loading alone: the library registers its factory when it is loaded; here the program is linked
#    with --no-as-needed so that the library is loaded although no symbol of it is used.
foreach (variant autoinit loaded)
  add_executable(shadekit-plain-vtk-app-${variant} PlainVTKApplication.cxx)
  target_link_libraries(shadekit-plain-vtk-app-${variant} PRIVATE VTK::RenderingOpenGL2 VTK::FiltersSources VTK::IOImage)
  add_test(NAME ShadeKitRenderingEGL.PlainVTKApplication.${variant} COMMAND shadekit-plain-vtk-app-${variant})
  set_tests_properties(ShadeKitRenderingEGL.PlainVTKApplication.${variant} PROPERTIES
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:"
    PASS_REGULAR_EXPRESSION "vtkShadeKitEGLRenderWindow rendered" LABELS unit)
endforeach ()
target_link_libraries(shadekit-plain-vtk-app-autoinit PRIVATE ShadeKit::RenderingEGL)
vtk_module_autoinit(TARGETS shadekit-plain-vtk-app-autoinit MODULES
  VTK::RenderingOpenGL2 VTK::FiltersSources ShadeKit::RenderingEGL)
target_link_libraries(shadekit-plain-vtk-app-loaded PRIVATE
  "-Wl,--no-as-needed" ShadeKit::RenderingEGL "-Wl,--as-needed")
vtk_module_autoinit(TARGETS shadekit-plain-vtk-app-loaded MODULES VTK::RenderingOpenGL2 VTK::FiltersSources)

# The VTK_AUTOLOAD_PATH plugin: a program linked against VTK alone (no ShadeKit library at all)
# gets the EGL window from the environment; with SHADEKIT_SHADING_MAPPER=1 also ShadeKit's mapper.
add_executable(shadekit-plain-vtk-app-autoload PlainVTKApplication.cxx)
target_link_libraries(shadekit-plain-vtk-app-autoload PRIVATE VTK::RenderingOpenGL2 VTK::FiltersSources VTK::IOImage)
vtk_module_autoinit(TARGETS shadekit-plain-vtk-app-autoload MODULES VTK::RenderingOpenGL2 VTK::FiltersSources)
add_dependencies(shadekit-plain-vtk-app-autoload ShadeKitAutoload)
add_test(NAME ShadeKitRenderingEGL.Autoload.Window COMMAND shadekit-plain-vtk-app-autoload)
set_tests_properties(ShadeKitRenderingEGL.Autoload.Window PROPERTIES
  ENVIRONMENT "VTK_AUTOLOAD_PATH=${SHADEKIT_AUTOLOAD_DIR}" ENVIRONMENT_MODIFICATION "DISPLAY=unset:"
  PASS_REGULAR_EXPRESSION "vtkShadeKitEGLRenderWindow rendered \\(mapper vtkOpenGLPolyDataMapper\\)" LABELS unit)
add_test(NAME ShadeKitRenderingEGL.Autoload.ShadingMapper COMMAND shadekit-plain-vtk-app-autoload)
set_tests_properties(ShadeKitRenderingEGL.Autoload.ShadingMapper PROPERTIES
  ENVIRONMENT "VTK_AUTOLOAD_PATH=${SHADEKIT_AUTOLOAD_DIR};SHADEKIT_SHADING_MAPPER=1" ENVIRONMENT_MODIFICATION "DISPLAY=unset:"
  PASS_REGULAR_EXPRESSION "vtkShadeKitEGLRenderWindow rendered \\(mapper vtkShadeKitPolyDataMapper\\)" LABELS unit)
# With a display the plugin changes nothing: the program keeps VTK's X window (under Xvfb), with
# the plugin's variable set or not.
# (Not in the sanitizer build: VTK's own X window path, which these exercise, leaks in Mesa's and
# Xlib's code, which LeakSanitizer reports; ShadeKit's code is not on that path.)
find_program(SHADEKIT_XVFB_RUN xvfb-run)
if (SHADEKIT_XVFB_RUN AND NOT SHADEKIT_SANITIZE)
  foreach (variant set unset)
    add_test(NAME ShadeKitRenderingEGL.Autoload.DisplayKeepsTheXWindow.${variant}
      COMMAND "${SHADEKIT_XVFB_RUN}" -a $<TARGET_FILE:shadekit-plain-vtk-app-autoload>)
    set_tests_properties(ShadeKitRenderingEGL.Autoload.DisplayKeepsTheXWindow.${variant} PROPERTIES
      PASS_REGULAR_EXPRESSION "vtkXOpenGLRenderWindow rendered \\(mapper vtkOpenGLPolyDataMapper\\)" LABELS unit)
  endforeach ()
  set_tests_properties(ShadeKitRenderingEGL.Autoload.DisplayKeepsTheXWindow.set PROPERTIES
    ENVIRONMENT "VTK_AUTOLOAD_PATH=${SHADEKIT_AUTOLOAD_DIR}")
  set_tests_properties(ShadeKitRenderingEGL.Autoload.DisplayKeepsTheXWindow.unset PROPERTIES
    ENVIRONMENT_MODIFICATION "VTK_AUTOLOAD_PATH=unset:")
endif ()
