# Hostile input (ctest -L bad): the corpus of Testing/Data/Bad, listed in its cases.tsv, and the
# cases that are not plain files (FIFOs, devices, folders, links, odd output paths), set up at
# run time. The promise, checked by CheckBadInput.cmake for each: bad input gets exit status 2 and
# exactly one stderr line of ShadeKit's own naming the file and the problem; never a signal, a hang,
# a NaN image, or a file left behind. See Testing/Data/Bad/README.md.
#
# Uses from the including directory: the target shadekit, SHADEKIT_DATA_DIR.

get_filename_component(bad_data "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Bad" ABSOLUTE)
set(bad_check "${CMAKE_CURRENT_SOURCE_DIR}/CheckBadInput.cmake")
set(bad_out "${CMAKE_CURRENT_BINARY_DIR}/out")
# The scene runs: a copy of the corpus in the build tree, each mesh beside a one-object scene that
# names it, so that the scene's confinement applies as it would to a user's folder.
set(bad_scenes "${CMAKE_CURRENT_BINARY_DIR}/corpus")
file(REMOVE_RECURSE "${bad_scenes}")
file(COPY "${bad_data}/" DESTINATION "${bad_scenes}" PATTERN "*.py" EXCLUDE PATTERN "*.md" EXCLUDE PATTERN "*.tsv" EXCLUDE)
set(bad_special "${CMAKE_CURRENT_BINARY_DIR}/special")
set(bad_sk "$<TARGET_FILE:shadekit>")
set(bad_reference_image "${bad_data}/image_valid_4x4.png")
# Cases refused before any work is done: a hang or a slow path shows as a timeout.
set(bad_fast_cases scene_image_12000x12000.json)

# Writes `content` to `file` only when it differs (a configure run keeps the tests' inputs' dates).
function (bad_write_if_changed file content)
  if (EXISTS "${file}")
    file(READ "${file}" old)
    if (old STREQUAL content)
      return()
    endif ()
  endif ()
  file(WRITE "${file}" "${content}")
endfunction ()

# bad_add_test(<name> <status> [TIMEOUT s] [COMMAND ...] [DEFINES -D...]): one ctest running
# CheckBadInput.cmake; the command's list is passed with | for ;.
function (bad_add_test name status)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "TIMEOUT" "COMMAND;DEFINES")
  if (NOT arg_TIMEOUT)
    set(arg_TIMEOUT 30)
  endif ()
  math(EXPR inner "${arg_TIMEOUT} - 5") # the script reports a hang before ctest kills it
  list(JOIN arg_COMMAND "|" command)
  add_test(NAME "Bad.${name}"
    COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${command}" "-DEXPECT_STATUS=${status}" "-DTIMEOUT=${inner}"
      "-DSHADEKIT=${bad_sk}" ${arg_DEFINES} -P "${bad_check}")
  set_tests_properties("Bad.${name}" PROPERTIES
    TIMEOUT ${arg_TIMEOUT} ENVIRONMENT_MODIFICATION "DISPLAY=unset:" LABELS bad)
endfunction ()

# --- the corpus: one line of cases.tsv, one to two tests ----------------------------------------
# (Read line by line with string(FIND), not as a CMake list: a regex's brackets would confuse one.)
file(READ "${bad_data}/cases.tsv" manifest)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${bad_data}/cases.tsv")
set(line_number 0)
while (NOT manifest STREQUAL "")
  string(FIND "${manifest}" "\n" end)
  if (end EQUAL -1)
    set(line "${manifest}")
    set(manifest "")
  else ()
    string(SUBSTRING "${manifest}" 0 ${end} line)
    math(EXPR end "${end} + 1")
    string(SUBSTRING "${manifest}" ${end} -1 manifest)
  endif ()
  math(EXPR line_number "${line_number} + 1")
  if (line MATCHES "^[ \t]*(#|$)")
    continue()
  endif ()
  # file <TAB> status <TAB> regex [<TAB> # comment]
  if (NOT line MATCHES "^([^\t]+)\t([0-9]+)\t([^\t]+)(\t#.*)?$")
    message(FATAL_ERROR "${bad_data}/cases.tsv:${line_number}: expected 'file<TAB>status<TAB>regex[<TAB># comment]': ${line}")
  endif ()
  set(case "${CMAKE_MATCH_1}")
  set(status "${CMAKE_MATCH_2}")
  set(regex "${CMAKE_MATCH_3}")
  if (regex MATCHES ";")
    message(FATAL_ERROR "${bad_data}/cases.tsv:${line_number}: no ';' in a regex (it would split the test's arguments)")
  endif ()
  if (NOT regex STREQUAL "-")
    set(regex "(${regex})") # cmake -D would strip a value's enclosing '...' and trailing blanks
  endif ()
  set(file "${bad_data}/${case}")
  if (NOT EXISTS "${file}")
    message(FATAL_ERROR "${bad_data}/cases.tsv:${line_number}: ${case} does not exist (run make_bad_inputs.py)")
  endif ()
  set(timeout 30)
  if (case IN_LIST bad_fast_cases)
    set(timeout 10)
  endif ()
  string(MAKE_C_IDENTIFIER "${case}" id)
  get_filename_component(extension "${case}" LAST_EXT)
  string(TOLOWER "${extension}" extension)

  if (extension MATCHES "^\\.(png|exr|tif|tiff|jpg|jpeg|ppm|hdr|tga)$")
    # An image for shadekit compare: as both images, then as the second beside a valid one.
    set(expect "")
    if (status LESS 2 AND NOT regex STREQUAL "-")
      set(expect "-DEXPECT_STDOUT=${regex}")
    elseif (status GREATER_EQUAL 2)
      set(expect "-DEXPECT_STDERR=${regex}")
    endif ()
    bad_add_test("${case}.compare" ${status} TIMEOUT ${timeout}
      COMMAND ${bad_sk} compare "${file}" "${file}"
      DEFINES -DTOOL=compare "-DNAMES=${case}" "-DWORK_DIR=${bad_out}/${id}_compare" ${expect})
    # (The sanitizer build reads each image once for compare, and as a texture only when it is
    # valid: the same reader on the same bytes, each run a second under the sanitizers.)
    if (NOT SHADEKIT_SANITIZE)
      bad_add_test("${case}.compare_second" ${status} TIMEOUT ${timeout}
        COMMAND ${bad_sk} compare "${bad_reference_image}" "${file}"
        DEFINES -DTOOL=compare "-DNAMES=${case}" "-DWORK_DIR=${bad_out}/${id}_compare_second" ${expect})
    endif ()
    # The same image as a texture, on a plane of a one-object scene: an image compare refuses
    # is refused with the reader's message; one with NaN or infinite samples, which compare
    # reports, is refused as a texture (it would make the surface NaN); a valid one renders.
    bad_write_if_changed("${bad_scenes}/texture-of-${id}.json"
      "{\"image\": {\"width\": 32, \"height\": 32}, \"objects\": [{\"source\": {\"type\": \"plane\"}, \"material\": {\"texture\": \"${case}\"}}]}\n")
    set(dir "${bad_out}/${id}_texture")
    if (status EQUAL 0)
      bad_add_test("${case}.texture" 0 TIMEOUT ${timeout}
        COMMAND ${bad_sk} render "${bad_scenes}/texture-of-${id}.json" -o "${dir}/image.exr"
        DEFINES "-DWORK_DIR=${dir}" "-DCLEAN=image.exr" "-DEXPECT_FILE=image.exr" "-DFINITE=image.exr")
    elseif (NOT SHADEKIT_SANITIZE)
      set(texture_regex "${regex}")
      if (status EQUAL 1)
        set(texture_regex "(texel \\([0-9]+, [0-9]+\\) is (NaN|infinite))")
      endif ()
      bad_add_test("${case}.texture" 2 TIMEOUT ${timeout}
        COMMAND ${bad_sk} render "${bad_scenes}/texture-of-${id}.json" -o "${dir}/never.png"
        DEFINES "-DWORK_DIR=${dir}" "-DCLEAN=never.png" "-DEXPECT_NO_FILE=never.png"
          "-DNAMES=${case}|objects[0]" "-DEXPECT_STDERR=${texture_regex}")
    endif ()
    if (SHADEKIT_SANITIZE)
      # OpenImageIO's own leak on a broken PNG is suppressed by its frame (Testing/Support/lsan.supp),
      # which LeakSanitizer sees only with the slow unwinder: compare has it. A valid texture renders,
      # and the slow unwinder on each of the GL driver's allocations would take minutes: it keeps
      # the fast one (a valid image does not leak).
      set_tests_properties("Bad.${case}.compare" PROPERTIES
        ENVIRONMENT "ASAN_OPTIONS=${SHADEKIT_ASAN_OPTIONS}:fast_unwind_on_malloc=0")
    endif ()
    continue()
  endif ()

  if (case MATCHES "\\.(mha|mhd|nii|nii\\.gz|inr|inr\\.gz|vti|dcm)$")
    # A volume: shadekit info on the file, and shadekit render of a scene whose one object is
    # the volume ray cast (success: a finite .exr; failure: nothing written).
    set(expect "")
    if (status GREATER_EQUAL 2)
      set(expect "-DEXPECT_STDERR=${regex}")
    endif ()
    bad_add_test("${case}.info" ${status} TIMEOUT ${timeout}
      COMMAND ${bad_sk} info "${file}"
      DEFINES -DTOOL=info "-DNAMES=${case}" "-DWORK_DIR=${bad_out}/${id}_info" ${expect})
    bad_write_if_changed("${bad_scenes}/volume-of-${id}.json"
      "{\"objects\": [{\"volume\": {\"file\": \"${case}\", \"opacity\": [[0, 0.5]]}}]}\n")
    set(dir "${bad_out}/${id}_volume")
    if (status EQUAL 0)
      bad_add_test("${case}.volume" 0 TIMEOUT ${timeout}
        COMMAND ${bad_sk} render "${bad_scenes}/volume-of-${id}.json" -o "${dir}/image.exr"
        DEFINES "-DWORK_DIR=${dir}" "-DCLEAN=image.exr" "-DEXPECT_FILE=image.exr" "-DFINITE=image.exr")
    else ()
      bad_add_test("${case}.volume" ${status} TIMEOUT ${timeout}
        COMMAND ${bad_sk} render "${bad_scenes}/volume-of-${id}.json" -o "${dir}/never.png"
        DEFINES "-DWORK_DIR=${dir}" "-DCLEAN=never.png" "-DEXPECT_NO_FILE=never.png"
          "-DNAMES=${case}|objects[0]" "-DEXPECT_STDERR=${regex}")
    endif ()
    continue()
  endif ()

  # A scene or a mesh for shadekit render. Success: a finite .exr (it keeps NaN and Inf).
  # Failure: never.png must not appear, nor anything else in the test's folder.
  set(runs direct)
  # The mesh as the only object of a scene beside it (in the corpus's copy); the scene's name
  # does not contain the mesh's, so the message must name the mesh itself. Not in the sanitizer
  # build: there the mesh is read once, directly, by the same reader (the scene's own code is in
  # the corpus's scene cases and its fuzz target), which keeps CI's sanitizer stage short.
  if (NOT extension STREQUAL ".json" AND NOT SHADEKIT_SANITIZE)
    string(REPLACE "\\" "\\\\" json_path "${case}")
    string(REPLACE "\"" "\\\"" json_path "${json_path}")
    bad_write_if_changed("${bad_scenes}/scene-of-${id}.json" "{\"objects\": [{\"mesh\": \"${json_path}\"}]}\n")
    list(APPEND runs scene)
  endif ()
  foreach (run IN LISTS runs)
    set(dir "${bad_out}/${id}_${run}")
    set(input "${file}")
    set(name "${case}")
    set(names "${case}")
    set(extra "")
    if (run STREQUAL "scene")
      set(input "${bad_scenes}/scene-of-${id}.json")
      set(name "${case}.scene")
      set(names "${case}|objects[0]")
    endif ()
    if (status EQUAL 0)
      bad_add_test("${name}" 0 TIMEOUT ${timeout}
        COMMAND ${bad_sk} render "${input}" ${extra} -o "${dir}/image.exr"
        DEFINES "-DWORK_DIR=${dir}" "-DCLEAN=image.exr" "-DEXPECT_FILE=image.exr" "-DFINITE=image.exr")
    else ()
      bad_add_test("${name}" ${status} TIMEOUT ${timeout}
        COMMAND ${bad_sk} render "${input}" ${extra} -o "${dir}/never.png"
        DEFINES "-DWORK_DIR=${dir}" "-DCLEAN=never.png" "-DEXPECT_NO_FILE=never.png"
          "-DNAMES=${names}" "-DEXPECT_STDERR=${regex}")
    endif ()
  endforeach ()
endwhile ()

# --- cases that are not plain files, set up when the test runs ----------------------------------
# Each test has its folder special/<name>; what the test makes there (FIFOs, links, folders) is
# removed first and made again, and nothing else may appear in it.
set(cube "${SHADEKIT_DATA_DIR}/Meshes/cube.off")
function (bad_special name status)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "TIMEOUT;STDERR;TOOL" "COMMAND;DEFINES;NAMES")
  set(dir "${bad_special}/${name}")
  file(MAKE_DIRECTORY "${dir}")
  list(JOIN arg_NAMES "|" names)
  set(defines "-DWORK_DIR=${dir}" ${arg_DEFINES})
  if (DEFINED arg_STDERR)
    list(APPEND defines "-DEXPECT_STDERR=(${arg_STDERR})")
  endif ()
  if (names)
    list(APPEND defines "-DNAMES=${names}")
  endif ()
  if (arg_TOOL)
    list(APPEND defines "-DTOOL=${arg_TOOL}")
  endif ()
  if (NOT arg_TIMEOUT)
    set(arg_TIMEOUT 30)
  endif ()
  bad_add_test("Special.${name}" ${status} TIMEOUT ${arg_TIMEOUT} COMMAND ${arg_COMMAND} DEFINES ${defines})
endfunction ()
set(never_defines "-DCLEAN=never.png" "-DEXPECT_NO_FILE=never.png")

# A FIFO without a writer, as the scene, as a mesh (alone and in a scene), as an OBJ's material
# library and as a glTF buffer: refused at once (opening one for reading would wait for a writer).
bad_special(FifoScene 2 TIMEOUT 10 COMMAND ${bad_sk} render fifo.json -o never.png
  DEFINES "-DCLEAN=fifo.json|never.png" -DMAKE_FIFOS=fifo.json -DEXPECT_NO_FILE=never.png
  NAMES fifo.json STDERR "fifo\\.json: cannot read the scene file: it is a FIFO")
bad_special(FifoMesh 2 TIMEOUT 10 COMMAND ${bad_sk} render fifo.stl -o never.png
  DEFINES "-DCLEAN=fifo.stl|never.png" -DMAKE_FIFOS=fifo.stl -DEXPECT_NO_FILE=never.png
  NAMES fifo.stl STDERR "fifo\\.stl: cannot read the mesh file: it is a FIFO")
bad_write_if_changed("${bad_special}/FifoMeshInScene/scene.json" "{\"objects\": [{\"mesh\": \"fifo.stl\"}]}\n")
bad_special(FifoMeshInScene 2 TIMEOUT 10 COMMAND ${bad_sk} render scene.json -o never.png
  DEFINES "-DCLEAN=fifo.stl|never.png" -DMAKE_FIFOS=fifo.stl -DEXPECT_NO_FILE=never.png
  NAMES "scene.json" "objects[0].mesh" STDERR "fifo\\.stl: cannot read the mesh file: it is a FIFO")
bad_write_if_changed("${bad_special}/FifoMaterialLibrary/mesh.obj"
  "mtllib fifo.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n")
bad_special(FifoMaterialLibrary 2 TIMEOUT 10 COMMAND ${bad_sk} render mesh.obj -o never.png
  DEFINES "-DCLEAN=fifo.mtl|never.png" -DMAKE_FIFOS=fifo.mtl -DEXPECT_NO_FILE=never.png
  NAMES mesh.obj STDERR "material library 'fifo\\.mtl': .*it is a FIFO")
file(READ "${bad_data}/gltf_missing_buffer.gltf" gltf)
string(REPLACE "gltf_no_such_buffer.bin" "fifo.bin" gltf "${gltf}")
bad_write_if_changed("${bad_special}/FifoGltfBuffer/mesh.gltf" "${gltf}")
bad_special(FifoGltfBuffer 2 TIMEOUT 10 COMMAND ${bad_sk} render mesh.gltf -o never.png
  DEFINES "-DCLEAN=fifo.bin|never.png" -DMAKE_FIFOS=fifo.bin -DEXPECT_NO_FILE=never.png
  NAMES mesh.gltf STDERR "buffer 'fifo\\.bin': .*it is a FIFO")

# /dev/zero (endless, unseekable) as the scene, as a mesh and as an image; by its own name and
# through links whose names say .json and .stl.
bad_special(DevZeroScene 2 TIMEOUT 10 COMMAND ${bad_sk} render /dev/zero -o never.png
  DEFINES ${never_defines} NAMES /dev/zero STDERR "/dev/zero: not a scene \\(\\.json\\) nor a mesh file")
bad_special(DevZeroSceneLink 2 TIMEOUT 10 COMMAND ${bad_sk} render zero.json -o never.png
  DEFINES "-DCLEAN=zero.json|never.png" "-DMAKE_LINKS=zero.json=/dev/zero" -DEXPECT_NO_FILE=never.png
  NAMES zero.json STDERR "zero\\.json: cannot read the scene file: it is a character device")
bad_special(DevZeroMesh 2 TIMEOUT 10 COMMAND ${bad_sk} render zero.stl -o never.png
  DEFINES "-DCLEAN=zero.stl|never.png" "-DMAKE_LINKS=zero.stl=/dev/zero" -DEXPECT_NO_FILE=never.png
  NAMES zero.stl STDERR "zero\\.stl: cannot read the mesh file: it is a character device")
foreach (variant Refused Allowed)
  bad_write_if_changed("${bad_special}/DevZeroMeshInScene${variant}/scene.json" "{\"objects\": [{\"mesh\": \"zero.stl\"}]}\n")
endforeach ()
bad_special(DevZeroMeshInSceneRefused 2 TIMEOUT 10 COMMAND ${bad_sk} render scene.json -o never.png
  DEFINES "-DCLEAN=zero.stl|never.png" "-DMAKE_LINKS=zero.stl=/dev/zero" -DEXPECT_NO_FILE=never.png
  NAMES scene.json zero.stl STDERR "objects\\[0\\]\\.mesh: .*zero\\.stl: refused: it resolves to /dev/zero")
bad_special(DevZeroMeshInSceneAllowed 2 TIMEOUT 10 COMMAND ${bad_sk} render scene.json --allow-any-path -o never.png
  DEFINES "-DCLEAN=zero.stl|never.png" "-DMAKE_LINKS=zero.stl=/dev/zero" -DEXPECT_NO_FILE=never.png
  NAMES scene.json zero.stl STDERR "objects\\[0\\]\\.mesh: .*zero\\.stl: cannot read the mesh file: it is a character device")
bad_special(CompareDevZero 2 TIMEOUT 10 COMMAND ${bad_sk} compare /dev/zero "${bad_reference_image}"
  TOOL compare NAMES /dev/zero STDERR "/dev/zero: cannot read the image: it is a character device")
bad_special(CompareDevZeroSecond 2 TIMEOUT 10 COMMAND ${bad_sk} compare "${bad_reference_image}" /dev/zero
  TOOL compare NAMES /dev/zero STDERR "/dev/zero: cannot read the image: it is a character device")

# A folder as the scene.
bad_special(DirectoryScene 2 TIMEOUT 10 COMMAND ${bad_sk} render folder.json -o never.png
  DEFINES "-DCLEAN=folder.json|never.png" -DMAKE_DIRS=folder.json -DEXPECT_NO_FILE=never.png
  NAMES folder.json STDERR "folder\\.json: cannot read the scene file: it is a directory")

# A scene whose mesh is a link pointing out of the scene's folder: refused, and accepted with
# --allow-any-path (a finite image).
foreach (variant Refused Allowed)
  bad_write_if_changed("${bad_special}/SymlinkMesh${variant}/scene.json" "{\"objects\": [{\"mesh\": \"link.off\"}]}\n")
endforeach ()
bad_special(SymlinkMeshRefused 2 COMMAND ${bad_sk} render scene.json -o never.png
  DEFINES "-DCLEAN=link.off|never.png" "-DMAKE_LINKS=link.off=${cube}" -DEXPECT_NO_FILE=never.png
  NAMES scene.json link.off
  STDERR "objects\\[0\\]\\.mesh: .*link\\.off: refused: it resolves to .*cube\\.off, which is outside the scene's folder")
bad_special(SymlinkMeshAllowed 0 COMMAND ${bad_sk} render scene.json --allow-any-path -o image.exr
  DEFINES "-DCLEAN=link.off|image.exr" "-DMAKE_LINKS=link.off=${cube}" -DEXPECT_FILE=image.exr -DFINITE=image.exr)

# Output names: 250 characters work; 256 (over NAME_MAX) fail cleanly, leaving nothing.
string(REPEAT "n" 246 long)
bad_special(OutputName250 0 COMMAND ${bad_sk} render "${cube}" -o "${long}.png"
  DEFINES "-DCLEAN=${long}.png" "-DEXPECT_FILE=${long}.png" "-DFINITE=${long}.png")
string(REPEAT "n" 252 too_long)
bad_special(OutputName256 2 COMMAND ${bad_sk} render "${cube}" -o "${too_long}.png"
  DEFINES "-DEXPECT_NO_FILE=${too_long}.png" NAMES "${too_long}.png" STDERR "the name is too long \\(256 characters. at most 255\\)")

# A link planted at the output path, pointing at a victim: the victim is left alone and the
# output becomes a regular file. The same for a dangling link and for a FIFO at the output path.
bad_special(PlantedOutputLink 0 COMMAND ${bad_sk} render "${cube}" -o planted.png
  DEFINES "-DCLEAN=planted.png|victim.txt" -DVICTIM=victim.txt "-DMAKE_LINKS=planted.png=victim.txt"
    -DEXPECT_FILE=planted.png -DFINITE=planted.png)
bad_special(DanglingOutputLink 0 COMMAND ${bad_sk} render "${cube}" -o dangling.png
  DEFINES "-DCLEAN=dangling.png|nowhere.png" "-DMAKE_LINKS=dangling.png=nowhere.png"
    -DEXPECT_FILE=dangling.png -DEXPECT_NO_FILE=nowhere.png -DFINITE=dangling.png)
bad_special(FifoAtOutputPath 0 TIMEOUT 10 COMMAND ${bad_sk} render "${cube}" -o fifo.png
  DEFINES -DCLEAN=fifo.png -DMAKE_FIFOS=fifo.png -DEXPECT_FILE=fifo.png -DFINITE=fifo.png)

# Output into a folder that does not exist: refused before rendering, nothing created.
bad_special(OutputIntoMissingFolder 2 TIMEOUT 10 COMMAND ${bad_sk} render "${cube}" -o missing/folder/out.png
  DEFINES -DCLEAN=missing -DEXPECT_NO_FILE=missing
  NAMES missing/folder/out.png STDERR "missing/folder/out\\.png: cannot write the image: .*No such file or directory")

# bench: a filter that matches nothing creates no output folder; --out needs a value.
bad_special(BenchNoMatchCreatesNothing 2 COMMAND ${bad_sk} bench --scenes NOMATCH --out bench-out
  DEFINES -DCLEAN=bench-out -DEXPECT_NO_FILE=bench-out
  TOOL bench NAMES NOMATCH STDERR "--scenes 'NOMATCH': no scene's or volume's name contains it")
bad_special(BenchOutNeedsAValue 2 TIMEOUT 10 COMMAND ${bad_sk} bench --out
  TOOL bench NAMES --out STDERR "--out needs a value")

# A size over the pixel limit is refused at once, naming the limit.
bad_special(SizeOverTheLimit 2 TIMEOUT 10 COMMAND ${bad_sk} render "${cube}" --size 12000x12000 -o never.png
  DEFINES ${never_defines} NAMES 12000x12000
  STDERR "--size 12000x12000 is 144000000 pixels, more than the 67108864 \\(8192x8192\\)")
