# An outside project using ShadeKit as a user would: find_package, link, autoinit.
#   cmake -S . -B build -DShadeKit_DIR=<ShadeKit build or install>/lib/cmake/ShadeKit
cmake_minimum_required(VERSION 3.16)
project(HeadlessSphere LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(ShadeKit REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS FiltersSources RenderingCore RenderingOpenGL2)

add_executable(HeadlessSphere HeadlessSphere.cxx)
target_link_libraries(HeadlessSphere PRIVATE
  ShadeKit::RenderingEGL ShadeKit::IOImage VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2)
# Registers VTK's OpenGL factory and ShadeKit's headless window factory, as any VTK program does.
vtk_module_autoinit(TARGETS HeadlessSphere MODULES
  ShadeKit::RenderingEGL VTK::RenderingOpenGL2)

enable_testing()
add_test(NAME HeadlessSphere COMMAND HeadlessSphere "${CMAKE_CURRENT_BINARY_DIR}/sphere.png")
