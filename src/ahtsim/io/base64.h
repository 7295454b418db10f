#pragma once
// Base64 (RFC 4648, standard alphabet) for the binary data of VTK XML files.
#include <optional>
#include <string>
#include <string_view>

namespace ahtsim::io {

/// Encodes bytes, with '=' padding.
std::string encode_base64(std::string_view bytes);

/// Decodes group by group (4 characters → 3 bytes, fewer where '=' pads the group), skipping
/// whitespace, so that concatenated separately padded encodings decode to the concatenated
/// bytes. nullopt on a character outside the alphabet, misplaced padding or a trailing
/// incomplete group.
std::optional<std::string> decode_base64(std::string_view text);

}  // namespace ahtsim::io
