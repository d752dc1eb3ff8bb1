# Run by ctest (a TEST_INCLUDE_FILES script written by s2sim_test): registers one ctest test per
# GoogleTest suite of an executable, `EXE --gtest_filter=Suite.*`. One process per suite rather
# than per test case: a suite's SetUpTestSuite (a generated split, a mined SUMO log, a started
# server) then runs once, not once per case, which under ASan was half of the sanitizer pass.
# The list is cached beside the executable and redone when the executable is newer.
#
# In: S2SIM_SUITES_EXE, S2SIM_SUITES_TARGET, S2SIM_SUITES_OPTIONAL, S2SIM_SUITES_LABELS,
#     S2SIM_SUITES_TIMEOUT, S2SIM_SUITES_WORKDIR, S2SIM_SUITES_CACHE.

if(NOT EXISTS "${S2SIM_SUITES_EXE}")
  if(S2SIM_SUITES_OPTIONAL)  # a slow test the sanitizer tree does not build
    return()
  endif()
  add_test("${S2SIM_SUITES_TARGET}_NOT_BUILT" "${S2SIM_SUITES_TARGET}_NOT_BUILT")
  return()
endif()

if(NOT EXISTS "${S2SIM_SUITES_CACHE}" OR "${S2SIM_SUITES_EXE}" IS_NEWER_THAN "${S2SIM_SUITES_CACHE}")
  execute_process(
    COMMAND "${S2SIM_SUITES_EXE}" --gtest_list_tests
    WORKING_DIRECTORY "${S2SIM_SUITES_WORKDIR}"
    OUTPUT_VARIABLE listing
    ERROR_VARIABLE listing_error
    RESULT_VARIABLE listing_result
    TIMEOUT 60)
  if(NOT listing_result EQUAL 0)
    message(FATAL_ERROR
      "${S2SIM_SUITES_EXE} --gtest_list_tests failed (${listing_result}): ${listing_error}")
  endif()
  string(REPLACE "\n" ";" lines "${listing}")
  set(content "")
  foreach(line IN LISTS lines)
    # Suite lines start in column 0 ("Suite." or "Prefix/Suite.  # TypeParam = ..."); cases are
    # indented.
    if(line MATCHES "^([^ #][^ ]*)\\.( .*)?$")
      set(suite "${CMAKE_MATCH_1}")
      string(APPEND content
        "add_test([==[${suite}]==] [==[${S2SIM_SUITES_EXE}]==] [==[--gtest_filter=${suite}.*]==])\n"
        "set_tests_properties([==[${suite}]==] PROPERTIES LABELS [==[${S2SIM_SUITES_LABELS}]==]"
        " TIMEOUT ${S2SIM_SUITES_TIMEOUT} WORKING_DIRECTORY [==[${S2SIM_SUITES_WORKDIR}]==])\n")
    endif()
  endforeach()
  file(WRITE "${S2SIM_SUITES_CACHE}" "${content}")
endif()
include("${S2SIM_SUITES_CACHE}")
