# cmake/source_digest.cmake on a small source tree: which edits change which digest, and the
# header is not rewritten when nothing did.
#   cmake -DSCRIPT=<cmake/source_digest.cmake> -DWORK=<scratch dir> -P source_digest_test.cmake
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE "${WORK}")
foreach(file sim/src/a.cpp scoring/include/s2sim/scoring/b.h policy/src/c.cpp docs/d.md
             scoring/notes.md app/src/e.cpp)
  file(WRITE "${WORK}/tree/${file}" "${file}\n")
endforeach()

function(digests out_scoring out_closed_loop)
  set(toolchain "GNU 12.2.0")
  if(ARGC GREATER 2)
    set(toolchain "${ARGV2}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${WORK}/tree -DOUT=${WORK}/digest.h
                          "-DTOOLCHAIN=${toolchain}" -P ${SCRIPT} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "source_digest.cmake failed: ${rc}")
  endif()
  file(READ "${WORK}/digest.h" header)
  string(REGEX MATCH "kScoringSourceDigest = \"([0-9a-f]+)\"" _ "${header}")
  set(scoring "${CMAKE_MATCH_1}")
  string(REGEX MATCH "kClosedLoopSourceDigest = \"([0-9a-f]+)\"" _ "${header}")
  set(closed_loop "${CMAKE_MATCH_1}")
  string(LENGTH "${scoring}" n1)
  string(LENGTH "${closed_loop}" n2)
  if(NOT n1 EQUAL 64 OR NOT n2 EQUAL 64)
    message(FATAL_ERROR "no SHA-256 digests in the header:\n${header}")
  endif()
  set(${out_scoring} ${scoring} PARENT_SCOPE)
  set(${out_closed_loop} ${closed_loop} PARENT_SCOPE)
endfunction()

function(expect what a b relation)
  if(relation STREQUAL "same" AND NOT a STREQUAL b)
    message(FATAL_ERROR "${what}: the digest changed (${a} -> ${b})")
  elseif(relation STREQUAL "differs" AND a STREQUAL b)
    message(FATAL_ERROR "${what}: the digest stayed ${a}")
  endif()
endfunction()

digests(s0 c0)
expect("two libraries sets" ${s0} ${c0} differs)
file(TIMESTAMP "${WORK}/digest.h" stamp0 "%s")
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
digests(s1 c1)
expect("scoring, same tree" ${s0} ${s1} same)
expect("closed loop, same tree" ${c0} ${c1} same)
file(TIMESTAMP "${WORK}/digest.h" stamp1 "%s")
if(NOT stamp0 STREQUAL stamp1)
  message(FATAL_ERROR "the header was rewritten although no digest changed")
endif()

# Docs, Markdown inside a library and the CLI's folder change neither digest.
file(APPEND "${WORK}/tree/docs/d.md" "more\n")
file(APPEND "${WORK}/tree/scoring/notes.md" "more\n")
file(APPEND "${WORK}/tree/app/src/e.cpp" "// more\n")
digests(s2 c2)
expect("scoring, docs edited" ${s0} ${s2} same)
expect("closed loop, docs edited" ${c0} ${c2} same)

# The policy host changes only the closed-loop digest.
file(APPEND "${WORK}/tree/policy/src/c.cpp" "// more\n")
digests(s3 c3)
expect("scoring, policy edited" ${s0} ${s3} same)
expect("closed loop, policy edited" ${c0} ${c3} differs)

# A scoring header changes both.
file(APPEND "${WORK}/tree/scoring/include/s2sim/scoring/b.h" "// more\n")
digests(s4 c4)
expect("scoring, header edited" ${s3} ${s4} differs)
expect("closed loop, header edited" ${c3} ${c4} differs)

# A renamed file with the same content, and another compiler, change both.
file(RENAME "${WORK}/tree/sim/src/a.cpp" "${WORK}/tree/sim/src/a2.cpp")
digests(s5 c5)
expect("scoring, file renamed" ${s4} ${s5} differs)
expect("closed loop, file renamed" ${c4} ${c5} differs)
digests(s6 c6 "Clang 14.0.6")
expect("scoring, other compiler" ${s5} ${s6} differs)
expect("closed loop, other compiler" ${c5} ${c6} differs)
file(REMOVE_RECURSE "${WORK}")
