file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS *_bench.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lineloc_tools benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE LINELOC_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
                             LINELOC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
endforeach()
