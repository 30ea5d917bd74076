# The Python door: a pybind11 module `tethys` over the static libraries (which the top-level
# CMakeLists.txt builds position-independent for it), and a CTest that runs python/example.py.
pybind11_add_module(tethys_python MODULE tethys_module.cpp)
set_target_properties(tethys_python PROPERTIES OUTPUT_NAME tethys)
target_link_libraries(tethys_python PRIVATE tethys_io tethys_bem tethys_mesher)

# The example is the test: it solves the bundled hemisphere and checks Hulme's heave added mass.
add_test(NAME PythonExample
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/example.py ${PROJECT_SOURCE_DIR}/meshes/hemisphere.gdf)
set_tests_properties(PythonExample PROPERTIES ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:tethys_python>" TIMEOUT 300)
