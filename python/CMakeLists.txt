# python/: the occsim module for Debian's /usr/bin/python3 (pybind11 2.10 from Debian), built into
# build/python/ (PYTHONPATH=build/python); the tests run it with python3-pytest from ctest.
# NO_EXTRAS: no link-time optimization (it took 40 s of the module's link on 2 cores, for code
# that is occsim's libraries, already optimized).
pybind11_add_module(occsim_python MODULE NO_EXTRAS occsim_module.cpp)
set_target_properties(occsim_python PROPERTIES OUTPUT_NAME occsim)
target_link_libraries(occsim_python PRIVATE occsim_app occsim_warnings)
# pybind11's headers trip -Wshadow and -Wconversion: they are included as system headers.
target_include_directories(occsim_python SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS})
