// Base64 against RFC 4648's own test vectors (section 10).
#include "scenes/base64.h"

#include <doctest/doctest.h>

using namespace occsim::scenes;

TEST_CASE("base64 encodes and decodes RFC 4648's test vectors") {
  const std::pair<const char*, const char*> vectors[] = {{"", ""},
                                                         {"f", "Zg=="},
                                                         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},
                                                         {"foob", "Zm9vYg=="},
                                                         {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& v : vectors) {
    CAPTURE(v.first);
    CHECK(base64_text(v.first) == v.second);
    REQUIRE(base64_bytes(v.second).has_value());
    CHECK(*base64_bytes(v.second) == v.first);
  }
}

TEST_CASE("base64 refuses text that is not base64") {
  for (const char* bad : {"Zg=", "Zg", "Z===", "Zm9v\n", "Zm9 ", "Zg==Zg==", "Z=g=", "Zm-v"}) {
    CAPTURE(bad);
    CHECK_FALSE(base64_bytes(bad).has_value());
  }
}
