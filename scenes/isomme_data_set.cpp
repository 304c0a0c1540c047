#include "scenes/isomme_data_set.h"

namespace occsim::scenes::isomme {

std::optional<std::string> value_of(const std::vector<Field>& fields, std::string_view name) {
  for (const Field& f : fields)
    if (f.name == name) return f.value;
  return std::nullopt;
}

std::optional<ChannelCode> decode_channel_code(std::string_view code) {
  if (code.size() != 16) return std::nullopt;
  ChannelCode c;
  c.test_object = code[0];
  c.position = code[1];
  c.main_location = code.substr(2, 4);
  c.fine_location_1 = code.substr(6, 2);
  c.fine_location_2 = code.substr(8, 2);
  c.fine_location_3 = code.substr(10, 2);
  c.dimension = code.substr(12, 2);
  c.direction = code[14];
  c.filter_class = code[15];
  return c;
}

std::optional<int> cfc_of_filter_class(char filter_class) {
  switch (filter_class) {
    case 'A': return 1000;
    case 'B': return 600;
    case 'C': return 180;
    case 'D': return 60;
    default: return std::nullopt;
  }
}

}  // namespace occsim::scenes::isomme
