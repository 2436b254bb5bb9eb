pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

# ---- unit tests (cmocka), against the shared libraries -------------------
foreach(t api bearing sfd misalign2x rub spectrum model model_file static_solve
          sim sim_linear sim_reference sim_step_check reference)
  add_executable(test_${t} unit/test_${t}.c)
  target_link_libraries(test_${t} PRIVATE rotorsfd sfdopt PkgConfig::CMOCKA rsfd_deps)
  add_test(NAME unit_${t} COMMAND test_${t})
endforeach()
# the right-hand side's inlined kernels (internal headers), against the
# static archive, whose hidden symbols are still reachable
add_executable(test_pair_kernels unit/test_pair_kernels.c)
target_link_libraries(test_pair_kernels PRIVATE rotorsfd_static PkgConfig::CMOCKA rsfd_deps)
add_test(NAME unit_pair_kernels COMMAND test_pair_kernels)
# the coupling, also through its kernel (coupling_kernel.h)
add_executable(test_coupling unit/test_coupling.c)
target_link_libraries(test_coupling PRIVATE rotorsfd_static PkgConfig::CMOCKA rsfd_deps)
add_test(NAME unit_coupling COMMAND test_coupling)
# libsfdopt's unit tests: tests/unit/test_sfdopt_*.c, each linked to libsfdopt
# only (it knows nothing of rotors). Tests of internals (test_sfdopt_internal_*)
# link the static archive, whose hidden symbols are still reachable.
file(GLOB SFDOPT_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_sfdopt_*.c)
foreach(src ${SFDOPT_UNIT_TESTS})
  get_filename_component(t ${src} NAME_WE)
  add_executable(${t} ${src})
  if(t MATCHES "^test_sfdopt_internal_")
    target_link_libraries(${t} PRIVATE sfdopt_static PkgConfig::CMOCKA rsfd_deps)
  else()
    target_link_libraries(${t} PRIVATE sfdopt PkgConfig::CMOCKA rsfd_deps)
  endif()
  target_compile_definitions(${t} PRIVATE RSFD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  string(REPLACE "test_" "unit_" name ${t})
  add_test(NAME ${name} COMMAND ${t})
endforeach()
if(TARGET test_model_file)
  target_compile_definitions(test_model_file PRIVATE RSFD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# ---- every public header compiles alone, as C99 and as C++ ---------------
file(GLOB RSFD_PUBLIC_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/include/rotorsfd/*.h)
foreach(h ${RSFD_PUBLIC_HEADERS})
  get_filename_component(stem ${h} NAME_WE)
  add_test(NAME header_c99_${stem}
    COMMAND ${CMAKE_C_COMPILER} -std=c99 -pedantic-errors -Wall -Wextra -Werror
            -fsyntax-only -I${PROJECT_SOURCE_DIR}/include -x c
            ${CMAKE_CURRENT_SOURCE_DIR}/headers/include_one.c -DRSFD_HEADER=<${h}>)
  add_test(NAME header_cxx_${stem}
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++11 -pedantic-errors -Wall -Wextra -Werror
            -fsyntax-only -I${PROJECT_SOURCE_DIR}/include -x c++
            ${CMAKE_CURRENT_SOURCE_DIR}/headers/include_one.c -DRSFD_HEADER=<${h}>)
endforeach()

# ---- only prefixed symbols are exported, SONAMEs are .so.0 ---------------
add_test(NAME abi_exports
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/abi/check_exports.sh
          $<TARGET_FILE:rotorsfd> rsfd_ $<TARGET_FILE:sfdopt> sfdopt_)

# ---- the ABI has not changed incompatibly since the recorded baseline ------
# (libabigail; skipped in sanitizer builds, whose instrumentation differs)
find_program(RSFD_ABIDIFF abidiff)
if(RSFD_ABIDIFF AND NOT RSFD_SANITIZE)
  add_test(NAME abi_compat
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/abi/check_compat.sh
            ${PROJECT_SOURCE_DIR}/include/rotorsfd ${CMAKE_CURRENT_SOURCE_DIR}/abi
            $<TARGET_FILE:rotorsfd> $<TARGET_FILE:sfdopt>)
elseif(NOT RSFD_ABIDIFF)
  message(STATUS "abidiff (abigail-tools) not found: the ABI compatibility test is skipped")
endif()

# ---- install to a temporary prefix, build consumers via pkg-config and
# find_package, run them (skipped in sanitizer builds: the consumers are
# built without the sanitizer runtime) ---------------------------------------
if(NOT RSFD_SANITIZE)
  add_test(NAME install_consumers
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/run.sh
            ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/install ${CMAKE_C_COMPILER}
            ${CMAKE_COMMAND})
endif()

# ---- the study example runs end to end on both libraries (a small study:
# 8 designs and 2 validation designs per state; `rotorsfd study`'s tests,
# tests/cli/study.sh, check the same pipeline's report in depth) -------------
if(TARGET study_example)
  add_test(NAME example_study COMMAND study_example 8 2)
endif()
# the pipeline's parts (tests/examples/test_study_pipeline.c)
if(TARGET study_pipeline)
  add_executable(test_study_pipeline examples/test_study_pipeline.c)
  target_link_libraries(test_study_pipeline PRIVATE study_pipeline PkgConfig::CMOCKA)
  add_test(NAME unit_study_pipeline COMMAND test_study_pipeline)
  # the findings' measures against hand-derived values (tests/examples/test_study_findings.c)
  add_executable(test_study_findings examples/test_study_findings.c)
  target_link_libraries(test_study_findings PRIVATE study_pipeline PkgConfig::CMOCKA ${RSFD_LIBM})
  add_test(NAME unit_study_findings COMMAND test_study_findings)
endif()

# ---- the rotorsfd command ---------------------------------------------------
add_subdirectory(cli)
