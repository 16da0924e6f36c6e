# The meshwire Python module, run by Debian's interpreter with pytest against the built
# meshwire-cli (the module's answers must be the CLI's).
add_test(NAME meshwire_python
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(meshwire_python PROPERTIES
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${MESHWIRE_PYTHONPATH};MESHWIRE_CLI=$<TARGET_FILE:meshwire-cli>;MESHWIRE_EXPECT_MODULE_DIR=${MESHWIRE_PYTHONPATH}/meshwire"
  TIMEOUT 600)
