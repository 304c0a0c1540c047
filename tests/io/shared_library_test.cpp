// Shared libraries loaded at run time: a library's function called through its pointer, and a
// missing library or symbol reported by name.
#include "io/shared_library.h"

#include <doctest/doctest.h>
#include <zlib.h>

#include <stdexcept>
#include <string>

using occsim::io::SharedLibrary;

TEST_CASE("a library loaded at run time gives its functions by name") {
  // zlib, which occsim links anyway: loading it again gives the library already in the process.
  const SharedLibrary z("libz.so.1", false, "apt-get install zlib1g");
  const auto version = z.function<const char*()>("zlibVersion");
  CHECK(std::string(version()) == zlibVersion());
}

TEST_CASE("a missing library or symbol is an error that names it and says what to do") {
  try {
    SharedLibrary("/nonexistent/liboccsim_none.so", true, "build it first");
    FAIL("loaded a library that does not exist");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    CHECK(what.rfind("cannot load /nonexistent/liboccsim_none.so: ", 0) == 0);
    CHECK(what.find("No such file or directory") != std::string::npos);
    CHECK(what.substr(what.size() - std::string(" (build it first)").size()) ==
          " (build it first)");
  }
  const SharedLibrary z("libz.so.1", false, "apt-get install zlib1g");
  CHECK_THROWS_WITH_AS(z.symbol("occsim_no_such_function"),
                       "libz.so.1 lacks occsim_no_such_function", std::runtime_error);
}
