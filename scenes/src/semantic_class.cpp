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
    case SemanticClass::kBackplate: return "backplate";
    case SemanticClass::kHandrail: return "handrail";
    case SemanticClass::kTowelBar: return "towel_bar";
    case SemanticClass::kFireAlarmPull: return "fire_alarm_pull";
    case SemanticClass::kThermostat: return "thermostat";
    case SemanticClass::kOutlet: return "outlet";
    case SemanticClass::kSanitizerDispenser: return "sanitizer_dispenser";
    case SemanticClass::kMailSlot: return "mail_slot";
    case SemanticClass::kDoorNumberPlaque: return "door_number_plaque";
    case SemanticClass::kDesk: return "desk";
    case SemanticClass::kMonitor: return "monitor";
    case SemanticClass::kKeyboard: return "keyboard";
    case SemanticClass::kTable: return "table";
    case SemanticClass::kChair: return "chair";
    case SemanticClass::kShelf: return "shelf";
    case SemanticClass::kCabinet: return "cabinet";
    case SemanticClass::kCabinetHandle: return "cabinet_handle";
    case SemanticClass::kRadiator: return "radiator";
    case SemanticClass::kPipe: return "pipe";
    case SemanticClass::kBin: return "bin";
    case SemanticClass::kBox: return "box";
    case SemanticClass::kPlant: return "plant";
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
      SemanticClass::kHinge,        SemanticClass::kDoorStop,    SemanticClass::kCoatHook,
      SemanticClass::kBackplate,
      SemanticClass::kHandrail,
      SemanticClass::kTowelBar,
      SemanticClass::kFireAlarmPull,
      SemanticClass::kThermostat,
      SemanticClass::kOutlet,
      SemanticClass::kSanitizerDispenser,
      SemanticClass::kMailSlot,
      SemanticClass::kDoorNumberPlaque,
      SemanticClass::kDesk,
      SemanticClass::kMonitor,
      SemanticClass::kKeyboard,
      SemanticClass::kTable,
      SemanticClass::kChair,
      SemanticClass::kShelf,
      SemanticClass::kCabinet,
      SemanticClass::kCabinetHandle,
      SemanticClass::kRadiator,
      SemanticClass::kPipe,
      SemanticClass::kBin,
      SemanticClass::kBox,
      SemanticClass::kPlant};
  return all;
}

bool is_handle(SemanticClass c) {
  return c == SemanticClass::kKnob || c == SemanticClass::kLever || c == SemanticClass::kPullBar;
}

bool is_distractor(SemanticClass c) { return static_cast<int>(c) >= 20; }

bool is_look_alike(SemanticClass c) { return static_cast<int>(c) >= 20 && static_cast<int>(c) < 40; }

bool is_clutter(SemanticClass c) { return static_cast<int>(c) >= 40; }

std::optional<SemanticClass> semantic_class_from_string(const std::string& s) {
  for (SemanticClass c : all_semantic_classes()) {
    if (to_string(c) == s) return c;
  }
  return std::nullopt;
}

int thesis_type(SemanticClass c) {
  if (c == SemanticClass::kKnob) return 1;
  if (c == SemanticClass::kLever || c == SemanticClass::kPullBar) return 2;
  return 0;
}

std::string to_string(Material m) { return material_names()[static_cast<int>(m)]; }

const std::vector<std::string>& material_names() {
  static const std::vector<std::string> names = {"matte", "painted", "brushed", "chrome", "glass", "dark"};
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
