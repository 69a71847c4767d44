#pragma once
// Semantic classes of scene geometry, as stored (one byte per pixel) in rendered label images,
// and the surface materials the sensor model distinguishes.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace doorsim::scenes {

/// Label image values. 0 means the pixel's ray hit nothing.
enum class SemanticClass : std::uint8_t {
  kNone = 0,
  kFloor = 1,
  kWall = 2,
  kDoor = 3,
  kFrame = 4,
  // Handles (thesis Type 1 = round knob, Type 2 = lever or horizontal bar).
  kKnob = 10,
  kLever = 11,
  kPullBar = 12,
  // Look-alike distractors (thesis Type 0).
  kDeadboltThumbturn = 20,
  kKeyCylinder = 21,
  kLightSwitch = 22,
  kCardReader = 23,
  kSign = 24,
  kPushPlate = 25,
  kKickPlate = 26,
  kHinge = 27,
  kDoorStop = 28,
  kCoatHook = 29,
  // More look-alikes (Type 0). kBackplate is a part class: the long plate and keyhole of a
  // lever_plate or knob_plate (the handle on it keeps its handle class).
  kBackplate = 30,
  kHandrail = 31,
  kTowelBar = 32,
  kFireAlarmPull = 33,
  kThermostat = 34,
  kOutlet = 35,
  kSanitizerDispenser = 36,
  kMailSlot = 37,
  kDoorNumberPlaque = 38,
  // Clutter: furniture and objects in front of the wall (Type 0). kMonitor and kKeyboard are
  // parts of a desk; kCabinetHandle is a cabinet's own handles (a handle, but not a door's).
  kDesk = 40,
  kMonitor = 41,
  kKeyboard = 42,
  kTable = 43,
  kChair = 44,
  kShelf = 45,
  kCabinet = 46,
  kCabinetHandle = 47,
  kRadiator = 48,
  kPipe = 49,
  kBin = 50,
  kBox = 51,
  kPlant = 52,
};

/// Snake-case name ("knob", "light_switch", "wall", …).
std::string to_string(SemanticClass c);
/// Every class with its label value, for documentation and label legends.
const std::vector<SemanticClass>& all_semantic_classes();
std::optional<SemanticClass> semantic_class_from_string(const std::string& s);
/// Door handles (10–12): the classes with a thesis type 1 or 2.
bool is_handle(SemanticClass c);
/// Every fixture class that is not a door handle (>= 20): look-alikes and clutter.
bool is_distractor(SemanticClass c);
/// Look-alikes mounted on a door or wall (20–39), kBackplate included.
bool is_look_alike(SemanticClass c);
/// Furniture and objects (>= 40), their parts (monitor, keyboard, cabinet handle) included.
bool is_clutter(SemanticClass c);
/// Thesis type of a class: 1 knob, 2 lever or bar, 0 anything else.
int thesis_type(SemanticClass c);

/// Surface finish. Chrome reflects the projector's pattern away (the sensor returns nothing
/// except near the mirror direction); brushed metal drops out partly. Glass lets the projector's
/// light through (the sensor sees what is behind a pane, or nothing); dark (black matte paint,
/// dark rubber) returns too little of the pattern at distance and at grazing angles.
enum class Material : std::uint8_t { kMatte = 0, kPainted = 1, kBrushed = 2, kChrome = 3, kGlass = 4, kDark = 5 };
std::string to_string(Material m);
std::optional<Material> material_from_string(const std::string& s);
const std::vector<std::string>& material_names();

}  // namespace doorsim::scenes
