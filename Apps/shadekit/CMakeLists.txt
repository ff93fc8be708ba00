# CLI11 (Debian's libcli11-dev, header-only): the command line's parser and its generated help.
# nlohmann-json (already the scene parser's): the benchmark reads the Cornell box's colours.json.
find_package(CLI11 2.1 CONFIG REQUIRED)

add_executable(shadekit
  shadekit.cxx
  shadekitArguments.cxx
  shadekitRender.cxx
  shadekitCompare.cxx
  shadekitInfo.cxx
  shadekitBench.cxx
  bench/shadekitBenchMatrix.cxx
  bench/shadekitBenchScene.cxx
  bench/shadekitBenchShapes.cxx
  bench/shadekitBenchReference.cxx
  bench/shadekitBenchRun.cxx
  bench/shadekitBenchReport.cxx
  bench/shadekitBenchPlot.cxx
  bench/shadekitBenchVolume.cxx
  bench/shadekitBenchStudy.cxx
  bench/shadekitBenchTexture.cxx
  bench/shadekitBenchTransparency.cxx
  bench/shadekitBenchShadows.cxx
  bench/shadekitBenchGlobal.cxx)
target_link_libraries(shadekit PRIVATE
  ShadeKit::Scene ShadeKit::SceneFormat ShadeKit::IOCore ShadeKit::IOImage ShadeKit::IOGeometry ShadeKit::RenderingEGL ShadeKit::RenderingShading
  ShadeKit::Lighting ShadeKit::Geometry ShadeKit::RenderingVolume ShadeKit::RenderingShadows ShadeKit::RenderingRayTraced ShadeKit::IOVolume ShadeKit::Phantom
  VTK::RenderingVolume VTK::RenderingVolumeOpenGL2 VTK::CommonCore VTK::FiltersGeneral VTK::RenderingCore VTK::RenderingOpenGL2 VTK::FiltersSources
  VTK::CommonComputationalGeometry VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContext2D
  VTK::RenderingContextOpenGL2 VTK::CommonDataModel CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(shadekit PRIVATE ${SHADEKIT_WARNING_FLAGS})
vtk_module_autoinit(TARGETS shadekit MODULES
  ShadeKit::RenderingEGL VTK::RenderingOpenGL2 VTK::RenderingContextOpenGL2 VTK::RenderingVolumeOpenGL2)
install(TARGETS shadekit RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
target_compile_definitions(shadekit PRIVATE SHADEKIT_VERSION="${PROJECT_VERSION}")
