#pragma once
// Escaping text for XML attribute values and character data (MJCF, junit.xml).
#include <string>

namespace doorsim {

/// & < > " ' as entities; everything else as is.
std::string xml_escape(const std::string& text);

}  // namespace doorsim
