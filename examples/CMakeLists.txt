foreach(ex forces host_integrator bench_forces sfd_quadrature_error bench_simulate)
  add_executable(${ex} ${ex}.c)
  target_link_libraries(${ex} PRIVATE rotorsfd ${RSFD_LIBM})
endforeach()

# the paper's study (examples/study.h, docs/study.md): one pipeline on both
# libraries, shared by `rotorsfd study`, the C example and the benchmark
find_package(Threads REQUIRED)
add_library(study_pipeline STATIC study_settings.c study_simulate.c study_surrogate.c
  study_pipeline.c study_paper.c study_findings.c)
target_include_directories(study_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(study_pipeline PUBLIC rotorsfd sfdopt Threads::Threads ${RSFD_LIBM})
foreach(ex study_example bench_study)
  add_executable(${ex} ${ex}.c)
  target_link_libraries(${ex} PRIVATE study_pipeline)
endforeach()

# the command-line program, installed as `rotorsfd` (docs/cli.md)
add_executable(rotorsfd_cli rotorsfd.c rotorsfd_args.c rotorsfd_output.c rotorsfd_plot.c
  rotorsfd_study.c gnuplot_util.c study_plot.c study_report_csv.c study_report_json.c
  study_report_md.c)
# installed next to its library under any prefix: find it relative to bin/
set_target_properties(rotorsfd_cli PROPERTIES OUTPUT_NAME rotorsfd
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(rotorsfd_cli PRIVATE study_pipeline rotorsfd PkgConfig::JANSSON ${RSFD_LIBM})
install(TARGETS rotorsfd_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# libsfdopt's benchmarks and examples: examples/sfdopt_*.c, linked to libsfdopt only
file(GLOB SFDOPT_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sfdopt_*.c)
foreach(src ${SFDOPT_EXAMPLES})
  get_filename_component(ex ${src} NAME_WE)
  add_executable(${ex} ${src})
  target_link_libraries(${ex} PRIVATE sfdopt ${RSFD_LIBM})
endforeach()
