#pragma once
// Internal interface between the parts of the .osim reader (frames and bodies, joints,
// forces). Not used outside io/osim.
#include <map>
#include <string>
#include <vector>

#include "ahtsim/io/osim/osim_xml.h"
#include "ahtsim/model/model.h"

namespace ahtsim::io::osim {

/// A frame fixed on a body: the body and the frame's offset in it.
struct FrameRef {
  std::string body;
  FrameOffset offset;
};

/// The offset `outer` ∘ `inner`: a frame given in a frame that is itself given in a body.
FrameOffset compose(const FrameOffset& outer, const FrameOffset& inner);

struct Context {
  const XmlDocument& doc;
  Model& model;
  bool recognise_ahtsim_laws = true;
  std::map<std::string, FrameRef> frames;  ///< by absolute path ("/bodyset/B/F") and body name
  std::vector<std::string> skipped;        ///< what was not imported, for the one warning
  std::vector<std::string> approximations; ///< what was imported with a documented change

  /// The frame a socket names, looked up first among `local` (a joint's own frames), then
  /// by absolute path, then by body name; fails at `at` when it names nothing known.
  FrameRef resolve(const pugi::xml_node& at, const std::string& path,
                   const std::map<std::string, FrameRef>* local = nullptr) const;
  /// A PhysicalOffsetFrame element resolved against its socket_parent.
  FrameRef offset_frame(const pugi::xml_node& frame, const std::string& owner_path,
                        const std::map<std::string, FrameRef>* local = nullptr) const;
};

/// Coordinate element (4.x and 3.3), axis left to the joint.
Coordinate read_coordinate(const XmlDocument& doc, const pugi::xml_node& node);
/// OpenSim 4 JointSet.
void read_joints(Context& c, const pugi::xml_node& jointset);
/// OpenSim 3.3 joint nested in body `child`.
void read_nested_joint(Context& c, const pugi::xml_node& joint, const std::string& child);
/// ForceSet and ContactGeometrySet.
void read_forces(Context& c, const pugi::xml_node& model_node);

}  // namespace ahtsim::io::osim
