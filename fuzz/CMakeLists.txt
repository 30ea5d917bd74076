# libFuzzer targets for the GDF and NEMOH mesh readers (scripts/fuzz.sh; not in CI). Built only
# with -DTETHYS_FUZZ=ON and clang (-fsanitize=fuzzer). Each target compiles the reader and the mesh
# checks itself, with coverage instrumentation, instead of linking the (CGAL-heavy) libraries.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TETHYS_FUZZ needs clang: cmake -DCMAKE_CXX_COMPILER=clang++ -DTETHYS_FUZZ=ON ...")
endif()
set(TETHYS_FUZZ_SOURCES ${PROJECT_SOURCE_DIR}/io/mesh_readers.cpp ${PROJECT_SOURCE_DIR}/mesher/panel_mesh.cpp
                        ${PROJECT_SOURCE_DIR}/mesher/mesh_checks.cpp)
foreach(target fuzz_gdf fuzz_nemoh)
  add_executable(${target} ${target}.cpp ${TETHYS_FUZZ_SOURCES})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  # -fno-sanitize-recover: undefined behaviour stops the run, so libFuzzer keeps the input.
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                         -fno-omit-frame-pointer -g)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target} PRIVATE Eigen3::Eigen assimp::assimp)
endforeach()
