#include "doorsim/scenes/semantic_class.h"

namespace doorsim::scenes {

std::string to_string(SemanticClass c) {
  switch (c) {
    case SemanticClass::kNone: return "none";
    case SemanticClass::kFloor: return "floor";
    case SemanticClass::kWall: return "wall";
    case SemanticClass::kDoor: return "door";
    case SemanticClass::kFrame: return "frame";
    case SemanticClass::kKnob: return "knob";
    case SemanticClass::kLever: return "lever";
    case SemanticClass::kPullBar: return "pull_bar";
    case SemanticClass::kDeadboltThumbturn: return "deadbolt_thumbturn";
    case SemanticClass::kKeyCylinder: return "key_cylinder";
    case SemanticClass::kLightSwitch: return "light_switch";
    case SemanticClass::kCardReader: return "card_reader";
    case SemanticClass::kSign: return "sign";
    case SemanticClass::kPushPlate: return "push_plate";
    case SemanticClass::kKickPlate: return "kick_plate";
    case SemanticClass::kHinge: return "hinge";
    case SemanticClass::kDoorStop: return "door_stop";
    case SemanticClass::kCoatHook: return "coat_hook";
  }
  return "unknown";
}

const std::vector<SemanticClass>& all_semantic_classes() {
  static const std::vector<SemanticClass> all = {
      SemanticClass::kNone,         SemanticClass::kFloor,       SemanticClass::kWall,
      SemanticClass::kDoor,         SemanticClass::kFrame,       SemanticClass::kKnob,
      SemanticClass::kLever,        SemanticClass::kPullBar,     SemanticClass::kDeadboltThumbturn,
      SemanticClass::kKeyCylinder,  SemanticClass::kLightSwitch, SemanticClass::kCardReader,
      SemanticClass::kSign,         SemanticClass::kPushPlate,   SemanticClass::kKickPlate,
      SemanticClass::kHinge,        SemanticClass::kDoorStop,    SemanticClass::kCoatHook};
  return all;
}

bool is_handle(SemanticClass c) {
  return c == SemanticClass::kKnob || c == SemanticClass::kLever || c == SemanticClass::kPullBar;
}

bool is_distractor(SemanticClass c) { return static_cast<int>(c) >= 20; }

int thesis_type(SemanticClass c) {
  if (c == SemanticClass::kKnob) return 1;
  if (c == SemanticClass::kLever || c == SemanticClass::kPullBar) return 2;
  return 0;
}

std::string to_string(Material m) { return material_names()[static_cast<int>(m)]; }

const std::vector<std::string>& material_names() {
  static const std::vector<std::string> names = {"matte", "painted", "brushed", "chrome"};
  return names;
}

std::optional<Material> material_from_string(const std::string& s) {
  const auto& names = material_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == s) return static_cast<Material>(i);
  }
  return std::nullopt;
}

}  // namespace doorsim::scenes
