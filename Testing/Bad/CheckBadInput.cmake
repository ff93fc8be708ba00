# Runs one `shadekit` command on hostile input and checks the promise of Testing/Data/Bad/README.md:
# the expected exit status (never a signal, never a hang), on failure exactly one stderr line of
# ShadeKit's own ("shadekit <tool>: ...") naming the file and the problem, no output file and no
# temporary file left behind; on success a regular output file without a NaN or infinite sample.
#
#   cmake -DCOMMAND=<|-list> -DEXPECT_STATUS=<n> [-DTOOL=render|compare|bench]
#         [-DEXPECT_STDERR=<regex>]   the single stderr line must match (status >= 2)
#         [-DEXPECT_STDOUT=<regex>]   stdout must match
#         [-DNAMES=<|-list>]          literal strings the stderr line must contain (file names)
#         [-DWORK_DIR=<dir>]          the command runs here; nothing new may be left in it
#                                     (besides EXPECT_FILE), no .sk-* temporary file at all
#         [-DCLEAN=<|-list>]          paths removed first (files, links or folders)
#         [-DMAKE_DIRS=<|-list>] [-DMAKE_FIFOS=<|-list>] [-DMAKE_LINKS=<|-list of link=target>]
#         [-DVICTIM=<path>]           written before the run, must be unchanged after it
#         [-DEXPECT_FILE=<path>]      must exist afterwards as a regular file (not a link)
#         [-DEXPECT_NO_FILE=<|-list>] must not exist afterwards (nor as a link)
#         [-DFINITE=<image>] -DSHADEKIT=<exe>  `shadekit compare image image` must exit 0
#         [-DTIMEOUT=<s>]             the command is killed after this long (default 20)
#         -P CheckBadInput.cmake
# Relative paths are relative to WORK_DIR. Lists use | in place of ; so that they survive add_test().
cmake_minimum_required(VERSION 3.16) # CMP0054: quoted arguments of if() are strings, not variables

foreach (list COMMAND NAMES CLEAN MAKE_DIRS MAKE_FIFOS MAKE_LINKS EXPECT_NO_FILE)
  if (DEFINED ${list})
    string(REPLACE "|" ";" ${list} "${${list}}")
  endif ()
endforeach ()
if (NOT DEFINED TIMEOUT)
  set(TIMEOUT 20)
endif ()
if (NOT DEFINED TOOL)
  set(TOOL render)
endif ()
if (NOT DEFINED WORK_DIR)
  set(WORK_DIR "${CMAKE_CURRENT_BINARY_DIR}")
endif ()
file(MAKE_DIRECTORY "${WORK_DIR}")

function (absolute out path)
  if (IS_ABSOLUTE "${path}")
    set(${out} "${path}" PARENT_SCOPE)
  else ()
    set(${out} "${WORK_DIR}/${path}" PARENT_SCOPE)
  endif ()
endfunction ()

# Every entry of WORK_DIR, hidden ones included.
function (list_entries out)
  file(GLOB entries LIST_DIRECTORIES true RELATIVE "${WORK_DIR}" "${WORK_DIR}/*" "${WORK_DIR}/.*")
  list(REMOVE_ITEM entries "." "..")
  list(REMOVE_DUPLICATES entries)
  list(SORT entries)
  set(${out} "${entries}" PARENT_SCOPE)
endfunction ()

# --- set up -------------------------------------------------------------------------------------
file(GLOB stale LIST_DIRECTORIES true "${WORK_DIR}/.sk-*") # left by an earlier, failed run
foreach (path IN LISTS CLEAN stale)
  absolute(path "${path}")
  if (IS_SYMLINK "${path}" OR EXISTS "${path}")
    file(REMOVE_RECURSE "${path}")
  endif ()
endforeach ()
foreach (path IN LISTS MAKE_DIRS)
  absolute(path "${path}")
  file(MAKE_DIRECTORY "${path}")
endforeach ()
foreach (path IN LISTS MAKE_FIFOS)
  absolute(path "${path}")
  execute_process(COMMAND mkfifo "${path}" RESULT_VARIABLE made)
  if (NOT made EQUAL 0)
    message(FATAL_ERROR "set-up: mkfifo ${path} failed: ${made}")
  endif ()
endforeach ()
foreach (pair IN LISTS MAKE_LINKS)
  string(FIND "${pair}" "=" eq)
  string(SUBSTRING "${pair}" 0 ${eq} link)
  math(EXPR after "${eq} + 1")
  string(SUBSTRING "${pair}" ${after} -1 target)
  absolute(link "${link}")
  file(CREATE_LINK "${target}" "${link}" SYMBOLIC)
endforeach ()
set(victim_text "a file the command must not touch\n")
if (DEFINED VICTIM)
  absolute(VICTIM "${VICTIM}")
  file(WRITE "${VICTIM}" "${victim_text}")
endif ()
list_entries(before)

# --- run ----------------------------------------------------------------------------------------
execute_process(COMMAND ${COMMAND} WORKING_DIRECTORY "${WORK_DIR}" TIMEOUT ${TIMEOUT}
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)

# --- check --------------------------------------------------------------------------------------
set(problems "")
if (NOT status MATCHES "^[0-9]+$")
  # A signal ("Segmentation fault", "Child aborted") or the timeout ("Process terminated due to timeout").
  string(APPEND problems "did not exit: ${status} (after at most ${TIMEOUT} s)\n")
elseif (NOT status EQUAL EXPECT_STATUS)
  string(APPEND problems "exit status ${status}, expected ${EXPECT_STATUS}\n")
endif ()

if (status MATCHES "^[0-9]+$" AND status GREATER_EQUAL 2)
  # Exactly one line, ShadeKit's own, naming the file and matching the expected problem.
  string(FIND "${err}" "\n" first_newline)
  string(LENGTH "${err}" err_length)
  math(EXPR last "${err_length} - 1")
  if (err STREQUAL "")
    string(APPEND problems "stderr is empty: the failure is not explained\n")
  elseif (NOT first_newline EQUAL last)
    string(REGEX MATCHALL "\n" newlines "${err}")
    list(LENGTH newlines count)
    string(APPEND problems "stderr has ${count} lines (or does not end in a newline), expected exactly one\n")
  endif ()
  if (NOT err MATCHES "^shadekit ${TOOL}: ")
    string(APPEND problems "stderr does not start with 'shadekit ${TOOL}: '\n")
  endif ()
  foreach (name IN LISTS NAMES)
    string(FIND "${err}" "${name}" found)
    if (found EQUAL -1)
      string(APPEND problems "stderr does not name '${name}'\n")
    endif ()
  endforeach ()
  if (DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
    string(APPEND problems "stderr does not match '${EXPECT_STDERR}'\n")
  endif ()
  # The regex must pin the problem, not just the file's name (glb_bad_magic.glb contains "magic").
  list(JOIN NAMES ": " names_alone)
  if (DEFINED EXPECT_STDERR AND "shadekit ${TOOL}: ${names_alone}: " MATCHES "${EXPECT_STDERR}")
    string(APPEND problems "the expected regex '${EXPECT_STDERR}' matches the file's name alone: make it name the problem\n")
  endif ()
elseif (NOT err STREQUAL "")
  string(APPEND problems "stderr is not empty (status ${status})\n")
endif ()
if (DEFINED EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  string(APPEND problems "stdout does not match '${EXPECT_STDOUT}'\n")
endif ()

# Nothing left behind: no temporary file ever, and on failure no new entry at all.
list_entries(after)
set(expected_new "")
if (DEFINED EXPECT_FILE)
  absolute(EXPECT_FILE "${EXPECT_FILE}")
  file(RELATIVE_PATH expected_new "${WORK_DIR}" "${EXPECT_FILE}")
endif ()
foreach (entry IN LISTS after)
  list(FIND before "${entry}" known)
  if (entry MATCHES "^\\.sk-")
    string(APPEND problems "${WORK_DIR}/${entry}: a temporary file was left behind\n")
  elseif (known EQUAL -1 AND NOT entry STREQUAL expected_new)
    string(APPEND problems "${WORK_DIR}/${entry}: left behind (it did not exist before the command)\n")
  endif ()
endforeach ()
foreach (path IN LISTS EXPECT_NO_FILE)
  absolute(path "${path}")
  if (EXISTS "${path}" OR IS_SYMLINK "${path}")
    string(APPEND problems "${path} exists, but nothing should have been written\n")
  endif ()
endforeach ()
if (DEFINED EXPECT_FILE AND NOT problems)
  if (IS_SYMLINK "${EXPECT_FILE}")
    string(APPEND problems "${EXPECT_FILE} is a symbolic link, expected the image itself\n")
  elseif (IS_DIRECTORY "${EXPECT_FILE}" OR NOT EXISTS "${EXPECT_FILE}")
    string(APPEND problems "${EXPECT_FILE} was not written as a regular file\n")
  endif ()
endif ()
if (DEFINED VICTIM)
  if (IS_SYMLINK "${VICTIM}" OR NOT EXISTS "${VICTIM}")
    string(APPEND problems "${VICTIM} (the victim) was replaced or removed\n")
  else ()
    file(READ "${VICTIM}" now)
    if (NOT now STREQUAL victim_text)
      string(APPEND problems "${VICTIM} (the victim) was overwritten through the link\n")
    endif ()
  endif ()
endif ()

# Never a NaN image: a successful render's image compares equal to itself (compare exits 1 on
# any NaN or infinite sample).
if (DEFINED FINITE AND NOT problems)
  absolute(FINITE "${FINITE}")
  execute_process(COMMAND "${SHADEKIT}" compare "${FINITE}" "${FINITE}" --threshold 0 TIMEOUT ${TIMEOUT}
    RESULT_VARIABLE finite_status OUTPUT_VARIABLE finite_out ERROR_VARIABLE finite_err)
  if (NOT finite_status EQUAL 0)
    string(APPEND problems "${FINITE} is not a finite image: compare says (${finite_status})\n${finite_out}${finite_err}")
  endif ()
endif ()

if (problems)
  list(JOIN COMMAND " " shown)
  message(FATAL_ERROR "command: ${shown}\n${problems}--- exit: ${status}\n--- stdout:\n${out}--- stderr:\n${err}")
endif ()
