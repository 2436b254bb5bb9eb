# Fuzz targets (docs/fuzzing.md). Each target fuzz_<name>.c is built twice:
#  - fuzz_replay_<name>, with the build's own compiler and fuzz_replay.c's
#    main(), which ctest runs on the committed corpus corpus/<name>/ in every
#    build (plain, scalar, sanitizers);
#  - fuzz_<name>, the libFuzzer program, when RSFD_FUZZ=ON (clang; the top
#    level compiles everything with -fsanitize=fuzzer-no-link,address,undefined).
# Targets link the static archive, so that the library's code is instrumented
# the same way as the target's.
foreach(name model_file)
  add_executable(fuzz_replay_${name} fuzz_${name}.c fuzz_replay.c)
  target_link_libraries(fuzz_replay_${name} PRIVATE rotorsfd_static ${RSFD_LIBM})
  add_test(NAME fuzz_corpus_${name}
    COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(RSFD_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.c)
    target_link_libraries(fuzz_${name} PRIVATE rotorsfd_static ${RSFD_LIBM})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
