# The Python package (python/s2sim: protocol, server, examples) tested with Debian's interpreter,
# which has numpy and msgpack. No build step: the tests import the sources via PYTHONPATH.
# Label "slow": they run no sanitized C++ code, so the sanitizer pass leaves them to the Release
# pass (about 2 minutes of CI time with the models' tests).
add_test(NAME python_s2sim
  COMMAND ${S2SIM_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/python/tests
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/python)
set_tests_properties(python_s2sim PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_SOURCE_DIR}/python;PYTHONDONTWRITEBYTECODE=1"
  LABELS slow
  TIMEOUT 900)
