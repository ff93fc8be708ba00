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
shadekit_factory_case(NoDisplay vtkHeadlessEGLRenderWindow "VTK_DEFAULT_OPENGL_WINDOW=unset:")
shadekit_factory_case(EmptyDisplay vtkHeadlessEGLRenderWindow
  "DISPLAY=set:" "VTK_DEFAULT_OPENGL_WINDOW=unset:")
shadekit_factory_case(DisplaySet vtkXOpenGLRenderWindow
  "DISPLAY=set::99" "VTK_DEFAULT_OPENGL_WINDOW=unset:")
shadekit_factory_case(DisplaySetAskEGL vtkHeadlessEGLRenderWindow
  "DISPLAY=set::99" "VTK_DEFAULT_OPENGL_WINDOW=set:vtkEGLRenderWindow")
shadekit_factory_case(DisplaySetAskHeadless vtkHeadlessEGLRenderWindow
  "DISPLAY=set::99" "VTK_DEFAULT_OPENGL_WINDOW=set:vtkHeadlessEGLRenderWindow")
shadekit_factory_case(NoDisplayForceX vtkXOpenGLRenderWindow
  "VTK_DEFAULT_OPENGL_WINDOW=set:vtkXOpenGLRenderWindow")
shadekit_factory_case(NoDisplayUnknownName vtkHeadlessEGLRenderWindow
  "VTK_DEFAULT_OPENGL_WINDOW=set:vtkNoSuchWindow")

# No EGL vendor at all (glvnd finds no driver): one clear error, no crash, nothing rendered.
shadekit_add_env_test(ShadeKitRenderingEGL.NoContext ShadeKitRenderingEGLTests ContextFailure.*
  ENVIRONMENT "SHADEKIT_EXPECT_NO_CONTEXT=1" "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json")

# Each platform on its own, where this machine has it (Mesa: device and surfaceless).
foreach (platform device surfaceless)
  shadekit_add_env_test("ShadeKitRenderingEGL.Platform.${platform}" ShadeKitRenderingEGLTests
    PlatformChoice.* ENVIRONMENT "SHADEKIT_EGL_PLATFORM=${platform}")
endforeach ()
