# Image-regression tests, command-line tests, the scene schema, and the outside example project.
# Every test runs headless: DISPLAY is removed from its environment.

# The scripts of the CLI and scene tests.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# --- Image tests: one line each, a scene of Data/Scenes and its baseline in Data/Baseline ------
add_executable(shadekit-image-test Cxx/ShadeKitImageTest.cxx)
target_link_libraries(shadekit-image-test PRIVATE
  ShadeKit::Scene ShadeKit::RenderingEGL VTK::TestingRendering VTK::CommonExecutionModel
  VTK::RenderingOpenGL2)
target_compile_options(shadekit-image-test PRIVATE ${SHADEKIT_WARNING_FLAGS})
vtk_module_autoinit(TARGETS shadekit-image-test MODULES ShadeKit::RenderingEGL VTK::RenderingOpenGL2)

set(SHADEKIT_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")

# shadekit_add_image_test(<scene name> [THRESHOLD t] [CPU]): renders Data/Scenes/<name>.json and
# compares it with Testing/Data/Baseline/<name>.png (or <name>_1.png, ... alternates). CPU: the
# scene is ray traced, path traced or solved by radiosity, seconds of arithmetic that the
# sanitizer build would make minutes; the same code runs there in the renderers' own tests.
function (shadekit_add_image_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "CPU" "THRESHOLD" "")
  if (arg_CPU AND SHADEKIT_SANITIZE)
    return ()
  endif ()
  if (NOT arg_THRESHOLD)
    set(arg_THRESHOLD 0.15)
  endif ()
  add_test(NAME "Image.${name}"
    COMMAND shadekit-image-test "${SHADEKIT_DATA_DIR}/Scenes/${name}.json"
      -V "${SHADEKIT_BASELINE_DIR}/${name}.png" -T "${SHADEKIT_TEST_TEMP_DIR}"
      --threshold "${arg_THRESHOLD}")
  set_tests_properties("Image.${name}" PROPERTIES
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:" LABELS image)
endfunction ()

shadekit_add_image_test(sphere_directional)
shadekit_add_image_test(point_and_spot)
shadekit_add_image_test(shading_models)
shadekit_add_image_test(torus_cylinder_parallel)
shadekit_add_image_test(mesh_formats)
shadekit_add_image_test(reflection_models)
# The lecture's figures
shadekit_add_image_test(lecture_terms)
shadekit_add_image_test(lecture_ks_shininess)
shadekit_add_image_test(lecture_coloured_lights)
shadekit_add_image_test(lecture_spot_cone)
shadekit_add_image_test(lecture_attenuation_opengl)
shadekit_add_image_test(lecture_attenuation_lecture)
shadekit_add_image_test(lecture_gouraud_highlight)
shadekit_add_image_test(lecture_interpolation)
shadekit_add_image_test(flat_rules)
# The lecture's wireframe versus shaded: wireframe (hidden lines removed), points, edges, surface
shadekit_add_image_test(representations)
# Textures: a textured sphere under each shading model, the three modes, the bent checkerboard of screen-space
# coordinates, and the filters on a receding checkerboard.
shadekit_add_image_test(textured_shading_models)
shadekit_add_image_test(texture_checkerboard_anomaly)
shadekit_add_image_test(texture_filters)
shadekit_add_image_test(texture_modes)
shadekit_add_image_test(normal_map)
# The lecture's transparency by interpolation, exact for any number of layers in any order
shadekit_add_image_test(transparency)
shadekit_add_image_test(transparency_one_peel)
shadekit_add_image_test(transparency_weighted)
shadekit_add_image_test(transparency_thin_shells)
shadekit_add_image_test(transparency_auto)
shadekit_add_image_test(transparency_vertex_opacity)
# Shadows: hard (a directional, a filtered spot and a point light, one receiver translucent) and soft
shadekit_add_image_test(shadows_hard)
shadekit_add_image_test(shadows_soft)
# The lecture's global model against its local one: one scene drawn by the raster renderer and by
# Whitted ray tracing (mirror, glass, shadows); area lights' penumbrae; the Cornell box path traced.
shadekit_add_image_test(global_local)
shadekit_add_image_test(global_whitted CPU)
shadekit_add_image_test(global_area_lights CPU)
shadekit_add_image_test(cornell_box_path CPU)
shadekit_add_image_test(cornell_box_radiosity CPU)
# renderer auto: the cheapest renderer within the error budget, measured on pilot images
shadekit_add_image_test(global_auto CPU)
# Volume against surface rendering: the skull both ways, the liver's labels smoothed and not, the
# phantom's projections and isosurface, a volume around a mesh.
shadekit_add_image_test(volume_skull)
shadekit_add_image_test(volume_liver_labels)
shadekit_add_image_test(volume_phantom)
shadekit_add_image_test(volume_and_mesh)
shadekit_add_image_test(fandisk_normals)
shadekit_add_image_test(real_meshes)
shadekit_add_image_test(auto_shading)

# Every scene of Data/Scenes must have its image test (a scene added without one fails here).
add_test(NAME Image.EverySceneHasATest
  COMMAND "${CMAKE_COMMAND}" -DSCENES=${SHADEKIT_DATA_DIR}/Scenes
    -DTESTS=${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt -P "${CMAKE_CURRENT_SOURCE_DIR}/Cli/CheckEverySceneTested.cmake")
set_tests_properties(Image.EverySceneHasATest PROPERTIES LABELS image)

# --- Command-line tests -------------------------------------------------------------------------
set(cli_out "${CMAKE_CURRENT_BINARY_DIR}/cli")
file(MAKE_DIRECTORY "${cli_out}")
set(invalid "${CMAKE_CURRENT_SOURCE_DIR}/Data/Invalid")
set(scenes "${SHADEKIT_DATA_DIR}/Scenes")

# shadekit_add_cli_test(<name> <exit status> COMMAND ... [STDOUT re] [STDERR re] [FILE path]
#                       [NO_FILE path] [THEN ... [THEN_STDOUT re]] [ENVIRONMENT ...]
#                       [STDERR_NOT re])
function (shadekit_add_cli_test name status)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "STDOUT;STDERR;STDERR_NOT;FILE;NO_FILE;THEN_STDOUT;FILE_MATCHES;FILE_DOES_NOT_MATCH"
    "COMMAND;THEN;ENVIRONMENT")
  list(JOIN arg_COMMAND "|" command)
  set(defines "-DCOMMAND=${command}" "-DEXPECT_STATUS=${status}")
  foreach (key STDOUT STDERR STDERR_NOT)
    if (DEFINED arg_${key})
      list(APPEND defines "-DEXPECT_${key}=${arg_${key}}")
    endif ()
  endforeach ()
  if (arg_FILE)
    list(APPEND defines "-DEXPECT_FILE=${arg_FILE}" "-DREMOVE_FIRST=${arg_FILE}")
  endif ()
  if (arg_NO_FILE)
    list(APPEND defines "-DEXPECT_NO_FILE=${arg_NO_FILE}" "-DREMOVE_FIRST=${arg_NO_FILE}")
  endif ()
  foreach (key FILE_MATCHES FILE_DOES_NOT_MATCH)
    if (DEFINED arg_${key})
      list(APPEND defines "-D${key}=${arg_${key}}")
    endif ()
  endforeach ()
  if (arg_THEN)
    list(JOIN arg_THEN "|" then)
    list(APPEND defines "-DTHEN=${then}")
    if (DEFINED arg_THEN_STDOUT)
      list(APPEND defines "-DTHEN_STDOUT=${arg_THEN_STDOUT}")
    endif ()
  endif ()
  add_test(NAME "CLI.${name}"
    COMMAND "${CMAKE_COMMAND}" ${defines} -P "${CMAKE_CURRENT_SOURCE_DIR}/Cli/CheckCommand.cmake")
  set_tests_properties("CLI.${name}" PROPERTIES
    ENVIRONMENT "${arg_ENVIRONMENT}" ENVIRONMENT_MODIFICATION "DISPLAY=unset:" LABELS cli)
endfunction ()

set(sk "$<TARGET_FILE:shadekit>")
set(never "${cli_out}/never-written.png") # error paths: this file must never appear

# Help and usage
shadekit_add_cli_test(Help 0 COMMAND ${sk} --help STDOUT "usage: shadekit <command>")
shadekit_add_cli_test(Version 0 COMMAND ${sk} --version STDOUT "shadekit [0-9.]+ \\(VTK 9\\.1")
shadekit_add_cli_test(NoArguments 2 COMMAND ${sk} STDERR "usage: shadekit")
shadekit_add_cli_test(UnknownCommand 2 COMMAND ${sk} paint STDERR "unknown command 'paint'")
shadekit_add_cli_test(RenderHelp 0 COMMAND ${sk} render --help STDOUT "usage: shadekit render")
shadekit_add_cli_test(CompareHelp 0 COMMAND ${sk} compare --help STDOUT "usage: shadekit compare")
shadekit_add_cli_test(InfoHelp 0 COMMAND ${sk} info --help STDOUT "usage: shadekit info")
# The loader looks for shadekit's libraries, and the plugin's, only along absolute paths: an empty
# or relative RUNPATH entry would load a library planted in the folder shadekit runs from.
shadekit_add_cli_test(LibrariesNotSearchedInTheCurrentFolder 0 COMMAND ${sk} info
  ENVIRONMENT "LD_DEBUG=libs" "VTK_AUTOLOAD_PATH=${SHADEKIT_AUTOLOAD_DIR}"
  STDERR "calling init: /[^ ]*libShadeKitAutoload" STDERR_NOT "trying file=[^/]")

# OpenImageIO (some 260 libraries) is loaded with the first image read or written, never at start:
# shadekit info runs without it, and a compare loads it.
shadekit_add_cli_test(OpenImageIONotLoadedAtStart 0 COMMAND ${sk} info
  ENVIRONMENT "LD_DEBUG=libs" STDERR "calling init: /[^ ]*libShadeKitIOImage" STDERR_NOT "libOpenImageIO")
shadekit_add_cli_test(OpenImageIOLoadedForAnImage 0
  COMMAND ${sk} compare "${CMAKE_CURRENT_SOURCE_DIR}/Data/Bad/image_valid_4x4.png" "${CMAKE_CURRENT_SOURCE_DIR}/Data/Bad/image_valid_4x4.png"
  ENVIRONMENT "LD_DEBUG=libs" STDERR "calling init: /[^ ]*libShadeKitOpenImageIO\\.so")

# info
shadekit_add_cli_test(Info 0 COMMAND ${sk} info
  STDOUT "window_class vtkShadeKitEGLRenderWindow.*egl_platform (device|surfaceless|default).*egl_vendor .*gl_vendor .*gl_renderer .*gl_version [0-9]")
shadekit_add_cli_test(InfoVtkVersion 0 COMMAND ${sk} info STDOUT "vtk_version 9\\.1")
shadekit_add_cli_test(InfoBadArgument 2 COMMAND ${sk} info --bogus STDERR "unexpected argument")
shadekit_add_cli_test(InfoNoEGL 3 COMMAND ${sk} info
  ENVIRONMENT "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json"
  STDERR "no EGL context; tried:.*device.*surfaceless.*default")

# info VOLUME: the real volumes, a DICOM file, and volumes written here that must be refused
set(ext "${SHADEKIT_EXTERNAL_DATA_DIR}")
shadekit_add_cli_test(Info.Volume.NIfTI 0 COMMAND ${sk} info "${ext}/itk/KmeansTest_T1UCharRaw.nii.gz"
  STDOUT "^format NIfTI-1\ndimensions 128 128 62\nspacing 2 2 3\norigin [-0-9.e]+ [-0-9.e]+ [-0-9.e]+\ndirection [-0-9. e]+\nfile_scalar_type short\nscalar_type short\ncomponents 1\nrange 0 255\n$")
shadekit_add_cli_test(Info.Volume.Template 0 COMMAND ${sk} info "${ext}/mricron/ch2.nii.gz"
  STDOUT "dimensions 181 217 181\nspacing 1 1 1\n.*direction -1 0 0  0 -1 0  0 0 1\n")
shadekit_add_cli_test(Info.Volume.INR 0 COMMAND ${sk} info "${ext}/cgal/liver.inr.gz"
  STDOUT "format INR\ndimensions 438 353 165\nspacing 0.61718[0-9]* 0.61718[0-9]* 1.3333[0-9]*\n.*scalar_type unsigned char\n")
shadekit_add_cli_test(Info.Volume.DICOM 0
  COMMAND ${sk} info /usr/lib/python3/dist-packages/pydicom/data/test_files/CT_small.dcm
  STDOUT "format DICOM\ndimensions 128 128 1\n.*origin -158.1358 -179.0358 -75.[67][0-9]*\n.*file_scalar_type short\n")
set(volume_header "ObjectType = Image\nNDims = 3\nElementType = MET_FLOAT\nBinaryData = True\n")
file(WRITE "${cli_out}/zero_spacing.mha"
  "${volume_header}DimSize = 2 2 2\nElementSpacing = 1 0 1\nElementDataFile = LOCAL\n01234567012345670123456701234567")
file(WRITE "${cli_out}/truncated.mha"
  "${volume_header}DimSize = 4 4 4\nElementSpacing = 1 1 1\nElementDataFile = LOCAL\n0123456789")
file(WRITE "${cli_out}/huge.mha"
  "${volume_header}DimSize = 16000 16000 16000\nElementSpacing = 1 1 1\nElementDataFile = LOCAL\n")
file(WRITE "${cli_out}/not_a_volume.nii" "plain text, not a NIfTI header")
shadekit_add_cli_test(Info.Volume.ZeroSpacing 2 COMMAND ${sk} info "${cli_out}/zero_spacing.mha"
  STDERR "^shadekit info: [^\n]*zero_spacing.mha: its voxel spacing along y is 0 \\(it must be a positive number\\)\n$")
shadekit_add_cli_test(Info.Volume.Truncated 2 COMMAND ${sk} info "${cli_out}/truncated.mha"
  STDERR "^shadekit info: [^\n]*truncated.mha: it is truncated: its header declares 256 bytes")
shadekit_add_cli_test(Info.Volume.Huge 2 COMMAND ${sk} info "${cli_out}/huge.mha"
  STDERR "^shadekit info: [^\n]*huge.mha: its header declares 16000 x 16000 x 16000 voxels of 4 bytes, more than the limit")
shadekit_add_cli_test(Info.Volume.NotAVolume 2 COMMAND ${sk} info "${cli_out}/not_a_volume.nii"
  STDERR "^shadekit info: [^\n]*not_a_volume.nii: its NIfTI header is cut short")
shadekit_add_cli_test(Info.Volume.Missing 2 COMMAND ${sk} info "${cli_out}/no_such_volume.nii"
  STDERR "^shadekit info: [^\n]*no_such_volume.nii: ")
file(MAKE_DIRECTORY "${cli_out}/no_dicom_here")
shadekit_add_cli_test(Info.Volume.EmptyFolder 2 COMMAND ${sk} info "${cli_out}/no_dicom_here"
  STDERR "no DICOM image series")
# render: a constant volume and a one-voxel-thick one are legal (an image, no NaN); a volume
# whose spacing is 0 is refused with the file named and nothing written.
file(WRITE "${cli_out}/constant.mha"
  "${volume_header}DimSize = 2 2 2\nElementSpacing = 1 1 1\nElementDataFile = LOCAL\n00000000000000000000000000000000")
file(WRITE "${cli_out}/thin.mha"
  "${volume_header}DimSize = 4 4 1\nElementSpacing = 1 1 1\nElementDataFile = LOCAL\n0000111122223333000011112222333300001111222233330000111122223333")
foreach (grid constant thin zero_spacing)
  file(WRITE "${cli_out}/volume_${grid}.json" "{ \"image\": { \"width\": 32, \"height\": 32 }, \"objects\": [
    { \"volume\": { \"file\": \"${grid}.mha\", \"opacity\": [[0, 0.5]], \"colour\": [[0, 1, 1, 1]] } },
    { \"source\": { \"type\": \"sphere\", \"radius\": 0.2 } } ] }")
endforeach ()
shadekit_add_cli_test(Render.Volume.Constant 0
  COMMAND ${sk} render "${cli_out}/volume_constant.json" -o "${cli_out}/volume_constant.png"
  FILE "${cli_out}/volume_constant.png" STDERR_NOT "NaN|ERR|Warning")
shadekit_add_cli_test(Render.Volume.OneVoxelThick 0
  COMMAND ${sk} render "${cli_out}/volume_thin.json" -o "${cli_out}/volume_thin.png"
  FILE "${cli_out}/volume_thin.png" STDERR_NOT "NaN|ERR|Warning")
shadekit_add_cli_test(Render.Volume.ZeroSpacing 2
  COMMAND ${sk} render "${cli_out}/volume_zero_spacing.json" -o "${never}"
  STDERR "volume_zero_spacing.json: objects\\[0\\]: [^\n]*zero_spacing.mha: its voxel spacing along y is 0"
  NO_FILE "${never}")
shadekit_add_cli_test(Info.Volume.WithEnv 2 COMMAND ${sk} info --env "${cli_out}/huge.mha"
  STDERR "--env takes no VOLUME")

# render: each output format, a mesh alone, --size
foreach (format png exr tif jpg)
  shadekit_add_cli_test("Render.${format}" 0
    COMMAND ${sk} render "${scenes}/sphere_directional.json" -o "${cli_out}/sphere.${format}"
    FILE "${cli_out}/sphere.${format}"
    THEN ${sk} compare "${cli_out}/sphere.${format}" "${cli_out}/sphere.${format}" --threshold 0
    THEN_STDOUT "rmse 0\n.*of 76800 ")
endforeach ()
shadekit_add_cli_test(Render.MeshAlone 0
  COMMAND ${sk} render "${SHADEKIT_DATA_DIR}/Meshes/cube.off" -o "${cli_out}/cube.png"
  FILE "${cli_out}/cube.png")
shadekit_add_cli_test(Render.Size 0
  COMMAND ${sk} render "${scenes}/sphere_directional.json" --size 64x32 -o "${cli_out}/small.png"
  FILE "${cli_out}/small.png"
  THEN ${sk} compare "${cli_out}/small.png" "${cli_out}/small.png" THEN_STDOUT "of 2048 ")

# render: overrides and the generated shaders. Gouraud lights in the vertex shader only; a scene
# without emission, attenuation, point lights or spots has none of their code: its variant's
# #defines switch their chunks' code off and it declares none of their uniforms.
set(dump "${cli_out}/shaders")
shadekit_add_cli_test(Render.DumpShadersGouraud 0
  COMMAND ${sk} render "${scenes}/shading_models.json" -o "${cli_out}/models1.png" --dump-shaders "${dump}1"
  FILE_MATCHES "${dump}1/2_gouraud.vert|sk_vertex_colours\\(vertexVCVSOutput")
shadekit_add_cli_test(Render.DumpShadersGouraudFragment 0
  COMMAND ${sk} render "${scenes}/shading_models.json" -o "${cli_out}/models2.png" --dump-shaders "${dump}2"
  FILE_DOES_NOT_MATCH "${dump}2/2_gouraud.frag|sk_shade|sk_lambert")
shadekit_add_cli_test(Render.DumpShadersPhong 0
  COMMAND ${sk} render "${scenes}/shading_models.json" -o "${cli_out}/models3.png" --dump-shaders "${dump}3"
  FILE_MATCHES "${dump}3/3_phong.frag|sk_phong_specular\\(N, L, V")
shadekit_add_cli_test(Render.DumpShadersNoAbsentFeatures 0
  COMMAND ${sk} render "${scenes}/shading_models.json" -o "${cli_out}/models4.png" --dump-shaders "${dump}4"
  FILE_DOES_NOT_MATCH "${dump}4/3_phong.frag|#define (SK_HAS_ATTENUATION|SK_HAS_EMISSION|SK_POINT_LIGHTS|SK_SPOT_LIGHTS) [1-9]|#define SK_REFLECTION 2|uniform vec3 (skEmission|skPoint|skSpot)")
# The speed/accuracy study, quick: its files and columns, and how the automatic choice did (at
# least 95% of the scenes within the budget, at most 1.2 times the cheapest method's cost).
set(bench_out "${cli_out}/bench")
# (The whole quick study, not in the sanitizer build: 48 s there, and its parts run below.)
if (NOT SHADEKIT_SANITIZE)
  shadekit_add_cli_test(Bench.Quick 0
    COMMAND ${sk} bench --quick --out "${bench_out}"
    STDOUT "auto: budget met on (9[5-9]|100)\\.[0-9]% of scenes.auto: cost ratio (0\\.[0-9]+|1\\.[01][0-9]|1\\.20) \\(median, against the cheapest method within budget\\).$"
    FILE_MATCHES "${bench_out}/results.csv|^scene,method,chose,triangles,width,height,samples,ms_median,ms_min,ms_max,build_ms,gpu_bytes,rmse,max_error,highlight_error,baseline"
    THEN ${sk} compare "${bench_out}/plots/sphere64_n10_l1_blinn_256.png" "${bench_out}/plots/sphere64_n10_l1_blinn_256.png"
    THEN_STDOUT "of 268800 ")
endif ()
# The volume part, quick, on the skull: its files and columns, VTK's two ray casters as rows, and
# the automatic choice within the budget (against ShadeKit's own fine reference).
shadekit_add_cli_test(Bench.QuickVolumes 0
  COMMAND ${sk} bench --quick --scenes skull --out "${bench_out}-volumes"
  STDOUT "volumes auto: budget met on 1 of 1 volumes"
  FILE_MATCHES "${bench_out}-volumes/volumes.csv|^volume,method,interpolation,sample_distance_voxels,chose,width,height,ms_median,ms_min,ms_max,first_ms,heap_bytes,rmse,max_error,baseline.skull_composite_128,vtk-fixed-point,trilinear,1,,128,128.*skull_composite_128,vtk-gpu,")
# The texture part, quick: its columns, VTK's stock mapper as the first row of each scene, every
# filter of ShadeKit's after it.
shadekit_add_cli_test(Bench.QuickTextures 0
  COMMAND ${sk} bench --quick --scenes checkerboard --out "${bench_out}-textures"
  STDOUT "textures: 12 rows in "
  FILE_MATCHES "${bench_out}-textures/textures.csv|^scene,method,size,repeats,ms_median,ms_min,ms_max,first_ms,rmse,max_error,baseline.checkerboard_x1_128,vtk mipmap,.*checkerboard_x8_128,anisotropic,")
# The transparency part, quick: the exact method first in each scene, within 2/255 of the blend
# computed on the CPU (RMSE 0.00...).
shadekit_add_cli_test(Bench.QuickTransparency 0
  COMMAND ${sk} bench --quick --scenes squares --out "${bench_out}-transparency"
  STDOUT "transparency: 12 rows in "
  FILE_MATCHES "${bench_out}-transparency/transparency.csv|^scene,method,layers,size,ms_median,ms_min,ms_max,first_ms,rmse,max_error,baseline.squares_2_96,exact,2,96,[^,]*,[^,]*,[^,]*,[^,]*,0\\.000[0-9]*,0\\.00[0-7][0-9]*,.*squares_8_96,exact,8,96,[^,]*,[^,]*,[^,]*,[^,]*,0\\.00[0-9]*,0\\.00[0-7][0-9]*,")
# Shadows: the umbra's boundary within 0.003 at 2048 texels; soft shadows of the disc light
# 0.30 to 0.45 wide (exactly 0.4 between its 0% and 100% points) with an RMSE under 0.05, where
# hard shadows are off by over 0.09.
shadekit_add_cli_test(Bench.QuickShadows 0
  COMMAND ${sk} bench --quick --scenes shadow --out "${bench_out}-shadows"
  STDOUT "shadows: 16 rows in "
  FILE_MATCHES "${bench_out}-shadows/shadows.csv|^scene,method,map,filter,light_size,boundary,penumbra,ms_median,ms_min,ms_max,first_ms,rmse,max_error,baseline.*shadow_sphere_128,shadekit,2048,0,0,0\\.00[0-2][0-9]*,,.*shadow_edge_128,shadekit,2048,0,0,,0,[^,]*,[^,]*,[^,]*,[^,]*,0\\.(09|1)[0-9]*,.*shadow_edge_128,shadekit pcss,2048,0,0\\.4,,0\\.(3[0-9]|4[0-4])[0-9]*,[^,]*,[^,]*,[^,]*,[^,]*,0\\.0[0-4][0-9]*,")
# Global effects: 4 scenes (shadows, reflections, transparency, the Cornell box) of 7 rows (raster;
# Whitted at 1 and 4 samples a pixel; the path tracer at 4, 16 and 64; the automatic choice), and
# 2 of radiosity on the Cornell box (120 and 80 mm patches), against the path tracer at 256, every
# number finite, the path tracer's error falling about as 1/sqrt(spp) (1.84 expected from 16 to 64
# against that reference; the images are the seeds', so the errors are the same every run), the
# radiosity rows within 0.02 of it on the box's surfaces, where the raster's direct light alone is
# over 0.03 off, and each scene's automatic choice delivering its budget of 0.05 (no auto row's
# RMSE from 0.05 up). (The CPU renderers under the sanitizers take several times as long: not in
# that build, as the whole quick study.)
if (NOT SHADEKIT_SANITIZE)
  set(global_cells "[^,]*,[^,]*,[^,]*,[^,]*")
  shadekit_add_cli_test(Bench.QuickGlobal 0
    COMMAND ${sk} bench --quick --scenes global --out "${bench_out}-global"
    STDOUT "path tracer RMSE at 16 over 64 spp: 1\\.[6-9][0-9]* .*global_cornell_96: .*auto 0\\.05 chose (raster|raytrace|pathtrace) .*global: 30 rows in "
    FILE_MATCHES "${bench_out}-global/global.csv|^scene,method,settings,spp,depth,ms_median,ms_min,ms_max,first_ms,rmse,max_error,baseline\n.*global_cornell_96,raster,[^,\n]*,,,${global_cells},0\\.(0[3-9]|[1-9])[0-9]*,.*global_cornell_96,radiosity 120 mm,\"hemicube: [0-9]+ elements, [0-9]+ shots, unshot share 0\\.00[0-5][0-9]*\",,,${global_cells},0\\.0[01][0-9]*,.*global_cornell_96,radiosity 80 mm,\"[^\"\n]*\",,,${global_cells},0\\.0[01][0-9]*,"
    FILE_DOES_NOT_MATCH "${bench_out}-global/global.csv|[Nn][Aa][Nn]|[Ii][Nn][Ff]|,auto 0\\.05,\"[^\"\n]*\",[^,\n]*,[^,\n]*,[^,\n]*,[^,\n]*,[^,\n]*,[^,\n]*,(0\\.(0[5-9]|[1-9])|[1-9])")
endif ()
# The two longest tests start first. A fresh build has no timings of ctest's own, and these two
# (60 to 80 s each on CI's two cores) starting among the last tests ran on their own at the end:
# the same suite took 245 s in one fresh-clone run and 325 s in the next.
# Neither is in the sanitizer build.
if (NOT SHADEKIT_SANITIZE)
  set_tests_properties(CLI.Bench.Quick PROPERTIES COST 80)
  set_tests_properties(CLI.Bench.QuickGlobal PROPERTIES COST 60)
endif ()
shadekit_add_cli_test(Bench.BadBudget 2 COMMAND ${sk} bench --budget 2 --out "${never}"
  STDERR "--budget '2': expected a number in \\(0, 1\\]")

# Flat shading lights each face once: on this coarse sphere under a directional light, in the
# vertex shader, with the provoking-vertex copy's face normals; constant shading has no lighting
# and no normals at all.
shadekit_add_cli_test(Render.DumpShadersFlatLightsFaces 0
  COMMAND ${sk} render "${scenes}/shading_models.json" -o "${cli_out}/models5.png" --dump-shaders "${dump}5"
  FILE_MATCHES "${dump}5/1_flat.vert|sk_vertex_colours\\(vertexVCVSOutput.xyz, normalMatrix \\* skFaceNormalMC")
shadekit_add_cli_test(Render.DumpShadersFlatFragmentUnlit 0
  COMMAND ${sk} render "${scenes}/shading_models.json" -o "${cli_out}/models6.png" --dump-shaders "${dump}6"
  FILE_DOES_NOT_MATCH "${dump}6/1_flat.frag|sk_shade|sk_lambert")
shadekit_add_cli_test(Render.DumpShadersConstantHasNoNormals 0
  COMMAND ${sk} render "${scenes}/shading_models.json" -o "${cli_out}/models7.png" --dump-shaders "${dump}7"
  FILE_DOES_NOT_MATCH "${dump}7/0_constant.vert|normalMC|sk_shade|sk_lambert")
shadekit_add_cli_test(Render.DumpShadersConstantFragment 0
  COMMAND ${sk} render "${scenes}/shading_models.json" -o "${cli_out}/models8.png" --dump-shaders "${dump}8"
  FILE_DOES_NOT_MATCH "${dump}8/0_constant.frag|normalVC|sk_shade|sk_lambert")
# Its colour is one uniform, ambient plus diffuse; an opaque draw discards nothing (the only
# "discard" left is in a comment of VTK's, "discard.").
shadekit_add_cli_test(Render.DumpShadersConstantColourIsOneUniform 0
  COMMAND ${sk} render "${scenes}/shading_models.json" -o "${cli_out}/models9.png" --dump-shaders "${dump}9"
  FILE_MATCHES "${dump}9/0_constant.frag|gl_FragData\\[0\\] = vec4\\(skUnlitColour, opacity\\)")
shadekit_add_cli_test(Render.DumpShadersOpaqueDiscardsNothing 0
  COMMAND ${sk} render "${scenes}/shading_models.json" -o "${cli_out}/models10.png" --dump-shaders "${dump}10"
  FILE_DOES_NOT_MATCH "${dump}10/3_phong.frag|discard[^.]")
shadekit_add_cli_test(Render.ShadingOverride 0
  COMMAND ${sk} render "${scenes}/sphere_directional.json" -o "${cli_out}/flat.png" --shading flat --reflection phong
    --dump-shaders "${cli_out}/override"
  FILE_MATCHES "${cli_out}/override/0_sphere.key|^flat phong directional=1")
shadekit_add_cli_test(Render.BadShading 2
  COMMAND ${sk} render "${scenes}/sphere_directional.json" -o "${never}" --shading toon
  STDERR "--shading 'toon': expected constant, flat, gouraud, phong or auto" NO_FILE "${never}")
shadekit_add_cli_test(Render.BadReflection 2
  COMMAND ${sk} render "${scenes}/sphere_directional.json" -o "${never}" --reflection mirror
  STDERR "--reflection 'mirror': expected phong, blinn, lambert or cook-torrance" NO_FILE "${never}")

# The CPU renderers from the command line: --renderer overrides the scene's (its progress line
# shows a trace ran); progress when asked for, or by default on a terminal (stderr is a pipe
# here: a pseudo-terminal in Cli/progress_on_a_terminal.py); the overrides' bad values refused;
# Ctrl-C or SIGTERM during a long path trace or radiosity solve stops it within seconds with
# 128 + the signal's number and no image (Cli/interrupt_render.py).
# Not in the sanitizer build, where a trace takes minutes.
if (NOT SHADEKIT_SANITIZE)
  shadekit_add_cli_test(Render.RendererOverrideWithProgress 0
    COMMAND ${sk} render "${scenes}/global_local.json" -o "${cli_out}/traced.png" --size 32x24
      --renderer pathtrace --samples 4 --max-depth 3 --seed 7 --progress
    STDERR "tracing: +100%" FILE "${cli_out}/traced.png")
  shadekit_add_cli_test(Render.NoProgressOffATerminal 0
    COMMAND ${sk} render "${scenes}/global_local.json" -o "${cli_out}/traced-quiet.png" --size 32x24
      --renderer raytrace
    STDERR_NOT "tracing" FILE "${cli_out}/traced-quiet.png")
  add_test(NAME CLI.Render.ProgressOnATerminalByDefault
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Cli/progress_on_a_terminal.py"
      "$<TARGET_FILE:shadekit>" "${scenes}/global_local.json" "${cli_out}/traced-terminal.png")
  set_tests_properties(CLI.Render.ProgressOnATerminalByDefault PROPERTIES
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:" LABELS cli)
  foreach (interrupt "pathtrace|global_local|SIGINT" "radiosity|cornell_box_radiosity|SIGTERM")
    string(REPLACE "|" ";" interrupt "${interrupt}")
    list(GET interrupt 0 kind)
    list(GET interrupt 1 scene)
    list(GET interrupt 2 signal)
    add_test(NAME "CLI.Render.Interrupted.${kind}.${signal}"
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Cli/interrupt_render.py"
        "$<TARGET_FILE:shadekit>" "${scenes}/${scene}.json" "${cli_out}/interrupted" "${kind}" "${signal}")
    set_tests_properties("CLI.Render.Interrupted.${kind}.${signal}" PROPERTIES
      ENVIRONMENT_MODIFICATION "DISPLAY=unset:" LABELS cli)
  endforeach ()
endif ()
shadekit_add_cli_test(Render.BadRenderer 2
  COMMAND ${sk} render "${scenes}/global_local.json" -o "${never}" --renderer scanline
  STDERR "--renderer 'scanline': expected raster, raytrace, pathtrace, radiosity or auto" NO_FILE "${never}")
shadekit_add_cli_test(Render.BadSamples 2
  COMMAND ${sk} render "${scenes}/global_local.json" -o "${never}" --renderer pathtrace --samples 0
  STDERR "--samples: Value 0 not in range 1 to 65536" NO_FILE "${never}")
shadekit_add_cli_test(Render.BadMaxDepth 2
  COMMAND ${sk} render "${scenes}/global_local.json" -o "${never}" --renderer raytrace --max-depth 65
  STDERR "--max-depth: Value 65 not in range 1 to 64" NO_FILE "${never}")

# render: every error path exits 2, says what is wrong on stderr, and writes nothing
shadekit_add_cli_test(Render.NoOutput 2 COMMAND ${sk} render "${scenes}/sphere_directional.json"
  STDERR "no output file")
shadekit_add_cli_test(Render.NoInput 2 COMMAND ${sk} render -o "${never}" STDERR "no scene" NO_FILE "${never}")
shadekit_add_cli_test(Render.UnknownOption 2 COMMAND ${sk} render "${scenes}/sphere_directional.json" --fast -o "${never}"
  STDERR "unknown option '--fast'" NO_FILE "${never}")
foreach (size 0x10 10x 10 x10 abcx5 20000x20000 -5x5)
  string(MAKE_C_IDENTIFIER "${size}" size_id)
  shadekit_add_cli_test("Render.BadSize.${size_id}" 2
    COMMAND ${sk} render "${scenes}/sphere_directional.json" --size ${size} -o "${never}"
    STDERR "--size '${size}': expected WxH" NO_FILE "${never}")
endforeach ()
shadekit_add_cli_test(Render.UnknownImageFormat 2
  COMMAND ${sk} render "${scenes}/sphere_directional.json" -o "${cli_out}/out.bmpx"
  STDERR "unknown image format" NO_FILE "${cli_out}/out.bmpx")
shadekit_add_cli_test(Render.UnwritableOutput 2
  COMMAND ${sk} render "${scenes}/sphere_directional.json" -o "${cli_out}/no/such/dir/out.png"
  STDERR "no/such/dir/out.png: cannot write" NO_FILE "${cli_out}/no/such/dir/out.png")
shadekit_add_cli_test(Render.MissingScene 2 COMMAND ${sk} render "${invalid}/no_such_scene.json" -o "${never}"
  STDERR "no_such_scene.json: cannot read the scene file: No such file or directory" NO_FILE "${never}")
shadekit_add_cli_test(Render.InvalidJson 2 COMMAND ${sk} render "${invalid}/invalid_json.json" -o "${never}"
  STDERR "invalid_json.json:5:3: invalid JSON" NO_FILE "${never}")
shadekit_add_cli_test(Render.UnknownKey 2 COMMAND ${sk} render "${invalid}/unknown_key.json" -o "${never}"
  STDERR "unknown_key.json: objects\\[0\\]\\.material\\.shinines: unknown key" NO_FILE "${never}")
shadekit_add_cli_test(Render.WrongType 2 COMMAND ${sk} render "${invalid}/wrong_type.json" -o "${never}"
  STDERR "wrong_type.json: lights\\[0\\]\\.position: expected an array of 3 numbers, got string" NO_FILE "${never}")
shadekit_add_cli_test(Render.MissingMesh 2 COMMAND ${sk} render "${invalid}/missing_mesh.json" -o "${never}"
  STDERR "objects\\[0\\]\\.mesh: .*no_such_mesh\\.obj: cannot read the file: No such file" NO_FILE "${never}")
shadekit_add_cli_test(Render.CorruptMesh 2 COMMAND ${sk} render "${invalid}/corrupt_mesh.json" -o "${never}"
  STDERR "truncated\\.off:4: file ends after 2 of 4 vertices" NO_FILE "${never}")
shadekit_add_cli_test(Render.NumberOverflow 2 COMMAND ${sk} render "${invalid}/overflow_number.json" -o "${never}"
  STDERR "overflow_number\\.json: invalid JSON: number overflow parsing '1e999'" NO_FILE "${never}")
shadekit_add_cli_test(Render.NaNMesh 2 COMMAND ${sk} render "${invalid}/nan_mesh.json" -o "${never}"
  STDERR "nan_vertex\\.stl: triangle 0, vertex 1 has a NaN" NO_FILE "${never}")
shadekit_add_cli_test(Render.NoObjects 2 COMMAND ${sk} render "${invalid}/empty_objects.json" -o "${never}"
  STDERR "objects: is empty" NO_FILE "${never}")
shadekit_add_cli_test(Render.MeshUnknownFormat 2 COMMAND ${sk} render "${invalid}/truncated.xyz" -o "${never}"
  STDERR "truncated\\.xyz: not a scene \\(\\.json\\) nor a mesh file ShadeKit reads" NO_FILE "${never}")
shadekit_add_cli_test(Render.NoEGL 3
  COMMAND ${sk} render "${scenes}/sphere_directional.json" -o "${never}"
  ENVIRONMENT "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json"
  STDERR "no OpenGL context: EGL failed on every platform" NO_FILE "${never}")

# Hostile input: the corpus of Testing/Data/Bad and the cases that need a FIFO, a link or a device.
add_subdirectory(Bad)

# compare, on the committed baselines (each scene's image is a different size or content)
set(b1 "${SHADEKIT_BASELINE_DIR}/sphere_directional.png")
set(b2 "${SHADEKIT_BASELINE_DIR}/point_and_spot.png")
set(b3 "${SHADEKIT_BASELINE_DIR}/shading_models.png")
shadekit_add_cli_test(Compare.Identical 0 COMMAND ${sk} compare "${b1}" "${b1}" --threshold 0
  STDOUT "rmse 0\npsnr inf dB\nmean_abs_error 0\nmax_abs_error 0 .*pixels_over_tolerance 0 of 76800")
shadekit_add_cli_test(Compare.OverThreshold 1 COMMAND ${sk} compare "${b1}" "${b2}" --threshold 0.01
  STDOUT "over threshold: rmse")
shadekit_add_cli_test(Compare.UnderThreshold 0 COMMAND ${sk} compare "${b1}" "${b2}" --threshold 1
  STDOUT "pixels_over_tolerance [1-9][0-9]* of 76800")
shadekit_add_cli_test(Compare.SizeMismatch 2 COMMAND ${sk} compare "${b1}" "${b3}" STDERR "differ in size")
shadekit_add_cli_test(Compare.MissingFile 2 COMMAND ${sk} compare "${b1}" "${cli_out}/nothing.png"
  STDERR "nothing\\.png")
shadekit_add_cli_test(Compare.NotAnImage 2 COMMAND ${sk} compare "${b1}" "${invalid}/truncated.off"
  STDERR "truncated\\.off")
shadekit_add_cli_test(Compare.OneFile 2 COMMAND ${sk} compare "${b1}" STDERR "expected two image files")
shadekit_add_cli_test(Compare.BadThreshold 2 COMMAND ${sk} compare "${b1}" "${b1}" --threshold much
  STDERR "--threshold needs a number")

# --- The scene format: every scene and the schema agree -----------------------------------------
add_test(NAME Scenes.MatchTheSchema
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Scripts/validate_scenes.py"
    "${SHADEKIT_DATA_DIR}/Scenes/scene.schema.json" "${SHADEKIT_DATA_DIR}/Scenes"
    --invalid "${invalid}/unknown_key.json" "${invalid}/wrong_type.json" "${invalid}/empty_objects.json")
set_tests_properties(Scenes.MatchTheSchema PROPERTIES LABELS scenes)
# The Cornell box's data: its meshes face the room (blocks outward), its colours.json is what the
# published spectra give, and its scenes use those colours.
add_test(NAME Scenes.CornellBoxGeometry
  COMMAND "${Python3_EXECUTABLE}" "${SHADEKIT_DATA_DIR}/Cornell/check_geometry.py")
add_test(NAME Scenes.CornellBoxColoursFromTheSpectra
  COMMAND "${Python3_EXECUTABLE}" "${SHADEKIT_DATA_DIR}/Cornell/spectra.py" --check
    "${SHADEKIT_DATA_DIR}/Scenes/cornell_box_path.json" "${SHADEKIT_DATA_DIR}/Scenes/cornell_box_radiosity.json")
set_tests_properties(Scenes.CornellBoxGeometry Scenes.CornellBoxColoursFromTheSpectra PROPERTIES LABELS scenes)

# --- An outside project: find_package(ShadeKit) against this build tree, built and run as a user would
# (A sanitizer build's libraries need the sanitizer runtime in the program that loads them.)
set(example_flags "")
if (SHADEKIT_SANITIZE)
  set(example_flags "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined"
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif ()
add_test(NAME Example.HeadlessSphere
  COMMAND "${CMAKE_CTEST_COMMAND}"
    --build-and-test "${PROJECT_SOURCE_DIR}/Examples/HeadlessSphere" "${CMAKE_CURRENT_BINARY_DIR}/HeadlessSphere"
    --build-generator "${CMAKE_GENERATOR}"
    --build-options "-DShadeKit_DIR=${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/ShadeKit"
      "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}" ${example_flags}
    --test-command HeadlessSphere "${CMAKE_CURRENT_BINARY_DIR}/HeadlessSphere/sphere.png")
set_tests_properties(Example.HeadlessSphere PROPERTIES
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:" LABELS example)

# The same example against an installed ShadeKit (cmake --install into a scratch prefix); and the
# installed VTK_AUTOLOAD_PATH plugin, from the folder the installed `shadekit info --env` names,
# gives a program built against VTK alone the headless window.
add_test(NAME Example.HeadlessSphereInstalled
  COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-prefix
    -DEXAMPLE=${PROJECT_SOURCE_DIR}/Examples/HeadlessSphere
    -DEXAMPLE_BUILD=${CMAKE_CURRENT_BINARY_DIR}/HeadlessSphereInstalled
    -DGENERATOR=${CMAKE_GENERATOR} -DCTEST=${CMAKE_CTEST_COMMAND}
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR} "-DEXTRA_OPTIONS=${example_flags}"
    -DPLAIN_PROGRAM=$<TARGET_FILE:shadekit-plain-vtk-app-autoload>
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Cli/InstallAndBuildExample.cmake")
set_tests_properties(Example.HeadlessSphereInstalled PROPERTIES
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:" LABELS example)

# Unmodified Python scripts for Debian's python3-vtk9, with the VTK_AUTOLOAD_PATH plugin and
# DISPLAY unset: ShadeKit's window, and with SHADEKIT_SHADING_MAPPER=1 ShadeKit's mapper.
#  - plain_vtk_script.py: ten lines that draw a Gouraud sphere;
#  - real_application.py: what real applications do with windows (depth peeling, textures, the
#    GPU volume ray caster, FXAA, multisampling, text, scalar bars, resizing, an interactor, a
#    tiled screenshot, a large window, windows created and destroyed), with its own checks.
# Any VTK error or warning they print fails the test. (/usr/bin/python3: Debian's, which has vtk.)
# (Not in the sanitizer build: Debian's Python is not instrumented, and cannot load a plugin that
# is; the plugin's code is exercised there by ShadeKitRenderingEGL.Autoload.* and
# ShadeKitRealApplicationTests.)
find_program(SHADEKIT_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(python_scripts PlainVTKScript plain_vtk_script.py RealApplication real_application.py)
find_program(SHADEKIT_XVFB_RUN xvfb-run)
if (NOT SHADEKIT_SANITIZE)
  while (python_scripts)
    list(POP_FRONT python_scripts name script)
    set(script "${CMAKE_CURRENT_SOURCE_DIR}/Python/${script}")
    foreach (variant window mapper)
      add_test(NAME Python.${name}.${variant} COMMAND "${SHADEKIT_SYSTEM_PYTHON}" "${script}")
      set_tests_properties(Python.${name}.${variant} PROPERTIES
        ENVIRONMENT_MODIFICATION "DISPLAY=unset:" FAIL_REGULAR_EXPRESSION "${SHADEKIT_VTK_DIAGNOSTICS}" LABELS python)
    endforeach ()
    set_tests_properties(Python.${name}.window PROPERTIES
      ENVIRONMENT "VTK_AUTOLOAD_PATH=${SHADEKIT_AUTOLOAD_DIR}"
      PASS_REGULAR_EXPRESSION "^vtkShadeKitEGLRenderWindow rendered \\(mapper vtkOpenGLPolyDataMapper\\)")
    set_tests_properties(Python.${name}.mapper PROPERTIES
      ENVIRONMENT "VTK_AUTOLOAD_PATH=${SHADEKIT_AUTOLOAD_DIR};SHADEKIT_SHADING_MAPPER=1"
      PASS_REGULAR_EXPRESSION "^vtkShadeKitEGLRenderWindow rendered \\(mapper vtkShadeKitPolyDataMapper\\)")
    # The script's image headless (plugin) and in VTK's X window (Xvfb, no plugin): equal to an
    # RMSE of 0.01, and nothing printed to stderr headless.
    if (SHADEKIT_XVFB_RUN) # (the X run: see Modules/RenderingEGL/Testing)
      add_test(NAME Python.${name}.SameImageAsTheXWindow
        COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=${SHADEKIT_SYSTEM_PYTHON};${script}"
          -DAUTOLOAD=${SHADEKIT_AUTOLOAD_DIR} -DXVFB_RUN=${SHADEKIT_XVFB_RUN} -DSHADEKIT=$<TARGET_FILE:shadekit>
          -DOUT=${cli_out} -DNAME=${name} -P "${CMAKE_CURRENT_SOURCE_DIR}/Cli/CompareWithXWindow.cmake")
      set_tests_properties(Python.${name}.SameImageAsTheXWindow PROPERTIES LABELS python)
      # With a display and both variables set, the plugin breaks nothing: VTK's X window, with
      # ShadeKit's mapper in it.
      add_test(NAME Python.${name}.DisplayKeepsTheXWindow
        COMMAND "${SHADEKIT_XVFB_RUN}" -a "${SHADEKIT_SYSTEM_PYTHON}" "${script}")
      set_tests_properties(Python.${name}.DisplayKeepsTheXWindow PROPERTIES
        ENVIRONMENT "VTK_AUTOLOAD_PATH=${SHADEKIT_AUTOLOAD_DIR};SHADEKIT_SHADING_MAPPER=1"
        PASS_REGULAR_EXPRESSION "^vtkXOpenGLRenderWindow rendered \\(mapper vtkShadeKitPolyDataMapper\\)"
        FAIL_REGULAR_EXPRESSION "${SHADEKIT_VTK_DIAGNOSTICS}" LABELS python)
    endif ()
  endwhile ()
  # With the mapper option, the script's Gouraud sphere is ShadeKit's own Gouraud rendering of the
  # same scene (plain_vtk_script.json), to an RMSE of 0.001; with VTK's mapper it is not.
  add_test(NAME Python.PlainVTKScript.GouraudIsShadeKitsGouraud
    COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=${SHADEKIT_SYSTEM_PYTHON};${CMAKE_CURRENT_SOURCE_DIR}/Python/plain_vtk_script.py"
      -DAUTOLOAD=${SHADEKIT_AUTOLOAD_DIR} -DSHADEKIT=$<TARGET_FILE:shadekit>
      -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/Python/plain_vtk_script.json -DTHRESHOLD=0.001
      -DOUT=${cli_out} -DNAME=gouraud -P "${CMAKE_CURRENT_SOURCE_DIR}/Cli/CompareWithShadeKitScene.cmake")
  set_tests_properties(Python.PlainVTKScript.GouraudIsShadeKitsGouraud PROPERTIES LABELS python)
endif ()
# The C++ program built against VTK alone, headless and in VTK's X window.
if (SHADEKIT_XVFB_RUN AND NOT SHADEKIT_SANITIZE)
  add_test(NAME CLI.PlainVTKProgram.SameImageAsTheXWindow
    COMMAND "${CMAKE_COMMAND}" "-DPROGRAM=$<TARGET_FILE:shadekit-plain-vtk-app-autoload>"
      -DAUTOLOAD=${SHADEKIT_AUTOLOAD_DIR} -DXVFB_RUN=${SHADEKIT_XVFB_RUN} -DSHADEKIT=$<TARGET_FILE:shadekit>
      -DOUT=${cli_out} -DNAME=cxx -P "${CMAKE_CURRENT_SOURCE_DIR}/Cli/CompareWithXWindow.cmake")
  set_tests_properties(CLI.PlainVTKProgram.SameImageAsTheXWindow PROPERTIES LABELS cli)
endif ()
shadekit_add_cli_test(Info.Env 0 COMMAND ${sk} info --env
  STDOUT "^export VTK_AUTOLOAD_PATH=${SHADEKIT_AUTOLOAD_DIR}\n")

# Agreement with an independent ray tracer: ShadeKit's Whitted ray tracer against POV-Ray 3.7 (PovRay.<scene>).
add_subdirectory(PovRay)
