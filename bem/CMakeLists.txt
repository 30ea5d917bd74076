# The free-surface Green-function BEM.
file(GLOB TETHYS_BEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tethys_bem STATIC ${TETHYS_BEM_SOURCES})
target_include_directories(tethys_bem PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${LAPACKE_INCLUDE_DIR})
target_link_libraries(tethys_bem PUBLIC tethys_mesher Eigen3::Eigen OpenMP::OpenMP_CXX
                      PRIVATE ${LAPACKE_LIBRARY} LAPACK::LAPACK BLAS::BLAS)
# The assembly's pair loop (influence_matrices.cpp) and the deep-water table's batch stages
# (green_deep_tabulated.cpp) vectorise only when the compiler may evaluate both sides of their
# selects: no code here relies on floating-point traps.
set_source_files_properties(influence_matrices.cpp green_deep_tabulated.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
