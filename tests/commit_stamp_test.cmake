# io/commit.cmake against git itself, in a scratch repository: a clean tree gives HEAD's commit, an edited
# tracked file appends -dirty, a tree outside git gives "unknown", and an unchanged commit leaves the
# generated file untouched (so a build with nothing new recompiles nothing).
#   cmake -DSCRIPT=io/commit.cmake -DWORK=<scratch dir> -P commit_stamp_test.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/repo ${WORK}/plain)
find_package(Git REQUIRED)

function(git)
  execute_process(COMMAND ${GIT_EXECUTABLE} -c user.name=t -c user.email=t@t -c commit.gpgsign=false ${ARGN}
                  WORKING_DIRECTORY ${WORK}/repo RESULT_VARIABLE failed OUTPUT_QUIET ERROR_QUIET)
  if(failed)
    message(FATAL_ERROR "git ${ARGN} failed")
  endif()
endfunction()

function(stamp dir out)
  # The scratch directory may lie inside another work tree (a build directory): git must not look above it.
  execute_process(COMMAND ${CMAKE_COMMAND} -E env GIT_CEILING_DIRECTORIES=${WORK}
                          ${CMAKE_COMMAND} -DSOURCE_DIR=${dir} -DOUT=${out} -P ${SCRIPT} RESULT_VARIABLE failed)
  if(failed)
    message(FATAL_ERROR "commit.cmake failed on ${dir}")
  endif()
endfunction()

function(expect_commit out commit)
  file(READ ${out} text)
  string(FIND "${text}" "kCommit = \"${commit}\";" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected commit ${commit} in ${out}, found:\n${text}")
  endif()
endfunction()

git(init -q)
file(WRITE ${WORK}/repo/a.txt "one\n")
git(add a.txt)
git(commit -q -m one)
execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${WORK}/repo
                OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE)

stamp(${WORK}/repo ${WORK}/clean.cpp)
expect_commit(${WORK}/clean.cpp ${head})

file(TIMESTAMP ${WORK}/clean.cpp before "%s")
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
stamp(${WORK}/repo ${WORK}/clean.cpp)
file(TIMESTAMP ${WORK}/clean.cpp after "%s")
if(NOT before STREQUAL after)
  message(FATAL_ERROR "an unchanged commit rewrote the generated file")
endif()

file(WRITE ${WORK}/repo/a.txt "two\n")
stamp(${WORK}/repo ${WORK}/dirty.cpp)
expect_commit(${WORK}/dirty.cpp ${head}-dirty)

stamp(${WORK}/plain ${WORK}/plain.cpp)
expect_commit(${WORK}/plain.cpp unknown)
