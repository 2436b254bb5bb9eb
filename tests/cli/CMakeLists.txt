# The rotorsfd command-line program (examples/rotorsfd.c, docs/cli.md).
if(TARGET rotorsfd_cli)
  add_test(NAME cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:rotorsfd_cli> ${PROJECT_SOURCE_DIR})
endif()
