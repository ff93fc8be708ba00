# Fuzz targets: each reader and the scene parser, on any bytes. With SHADEKIT_FUZZ (a clang build,
# `make fuzz`) they are libFuzzer programs built with ASan and UBSan; otherwise (the ordinary
# build) FuzzReplayMain.cxx runs them once over their corpus, so every build replays it.
#   corpus/<target>/      the committed corpus (minimised by scripts/fuzz.sh --merge)
#   seeds: the target's files of Data/Meshes and Testing/Data/Bad, copied at configure time
set(SHADEKIT_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz target runs in the test suite (SHADEKIT_FUZZ builds)")

function (shadekit_add_fuzz_target name source)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "EXTENSION" "LIBRARIES;SEEDS")
  set(target "shadekit-fuzz-${name}")
  if (SHADEKIT_FUZZ)
    add_executable("${target}" "${source}")
    target_link_options("${target}" PRIVATE -fsanitize=fuzzer)
  else ()
    add_executable("${target}" "${source}" FuzzReplayMain.cxx)
  endif ()
  target_link_libraries("${target}" PRIVATE ShadeKit::IOCore ${arg_LIBRARIES})
  target_compile_options("${target}" PRIVATE ${SHADEKIT_WARNING_FLAGS})
  if (DEFINED arg_EXTENSION)
    target_compile_definitions("${target}" PRIVATE SHADEKIT_FUZZ_EXTENSION="${arg_EXTENSION}")
  endif ()
  # Seeds: what the repository has of this format, good and bad.
  set(seeds "${CMAKE_CURRENT_BINARY_DIR}/seeds/${name}")
  file(REMOVE_RECURSE "${seeds}")
  file(MAKE_DIRECTORY "${seeds}" "${CMAKE_CURRENT_BINARY_DIR}/work/${name}")
  set(corpus "")
  if (IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
    set(corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
  endif ()
  foreach (pattern IN LISTS arg_SEEDS)
    file(GLOB files CONFIGURE_DEPENDS "${pattern}")
    if (files)
      file(COPY ${files} DESTINATION "${seeds}")
    endif ()
  endforeach ()
  if (SHADEKIT_FUZZ)
    # The corpus once (-runs=0), then mutations for a while: new inputs go to the build tree.
    add_test(NAME "Fuzz.${name}.Corpus" COMMAND "${target}" -runs=0 ${corpus} "${seeds}")
    add_test(NAME "Fuzz.${name}.Run"
      COMMAND "${target}" "${CMAKE_CURRENT_BINARY_DIR}/work/${name}" ${corpus} "${seeds}"
        -max_total_time=${SHADEKIT_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
        -close_fd_mask=2) # see ShadeKitFuzzTarget.h
    set_tests_properties("Fuzz.${name}.Run" PROPERTIES LABELS fuzz TIMEOUT 300
      DEPENDS "Fuzz.${name}.Corpus")
  else ()
    add_test(NAME "Fuzz.${name}.Corpus" COMMAND "${target}" ${corpus} "${seeds}")
  endif ()
  set_tests_properties("Fuzz.${name}.Corpus" PROPERTIES LABELS fuzz TIMEOUT 300
    ENVIRONMENT_MODIFICATION "DISPLAY=unset:")
endfunction ()

set(data "${PROJECT_SOURCE_DIR}/Data")
set(bad "${PROJECT_SOURCE_DIR}/Testing/Data/Bad")
foreach (format stl ply obj off gltf glb vtk vtp)
  shadekit_add_fuzz_target(${format} FuzzMeshReader.cxx EXTENSION ${format}
    LIBRARIES ShadeKit::IOGeometry VTK::CommonDataModel
    SEEDS "${data}/Meshes/*.${format}" "${bad}/*.${format}")
endforeach ()
shadekit_add_fuzz_target(mtl FuzzMaterialLibrary.cxx
  LIBRARIES ShadeKit::IOGeometry VTK::CommonDataModel
  SEEDS "${data}/Meshes/*.mtl" "${bad}/*.mtl")
shadekit_add_fuzz_target(scene FuzzSceneParser.cxx
  LIBRARIES ShadeKit::SceneFormat
  SEEDS "${data}/Scenes/*.json" "${bad}/*.json")

# Volumes: small valid seeds written here for the text formats (CMake cannot write NIfTI's binary
# header: the nii target starts from its committed corpus, a 364-byte oblique NIfTI-1).
set(volume_seeds "${CMAKE_CURRENT_BINARY_DIR}/volume-seeds")
file(MAKE_DIRECTORY "${volume_seeds}")
file(WRITE "${volume_seeds}/seed.mha" "ObjectType = Image\nNDims = 3\nDimSize = 3 2 2\nElementSpacing = 1 0.5 2\nOffset = 1 2 3\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\nabcdefghijkl")
string(REPEAT "\n" 151 inr_padding) # the header: 256 bytes
file(WRITE "${volume_seeds}/seed.inr"
  "#INRIMAGE-4#{\nXDIM=3\nYDIM=2\nZDIM=2\nVDIM=1\nTYPE=unsigned fixed\nPIXSIZE=8 bits\nCPU=decm\nVX=1\nVY=1\nVZ=2\n${inr_padding}##}\nabcdefghijkl")
# (.vti is read by VTK's XML reader alone, which leaks on a piece it cannot read: no target for it.)
foreach (format nii mha inr)
  shadekit_add_fuzz_target(${format} FuzzVolumeReader.cxx EXTENSION ${format}
    LIBRARIES ShadeKit::IOVolume VTK::CommonDataModel
    SEEDS "${volume_seeds}/*.${format}")
endforeach ()
# DICOM: the element-length walk and vtk-dicom behind it, from pydicom's small files (explicit and
# implicit VR, big endian, nested and private sequences, RLE and JPEG 2000 fragments).
set(pydicom "/usr/lib/python3/dist-packages/pydicom/data/test_files")
shadekit_add_fuzz_target(dcm FuzzVolumeReader.cxx EXTENSION dcm
  LIBRARIES ShadeKit::IOVolume VTK::CommonDataModel
  SEEDS "${pydicom}/MR_small.dcm" "${pydicom}/MR_small_implicit.dcm" "${pydicom}/MR_small_bigendian.dcm"
    "${pydicom}/JPEG2000.dcm" "${pydicom}/SC_rgb_rle.dcm" "${pydicom}/UN_sequence.dcm"
    "${pydicom}/nested_priv_SQ.dcm" "${pydicom}/priv_SQ.dcm" "${bad}/*.dcm")
