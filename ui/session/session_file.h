// Session files (JSON): the mesh path and content hash, every field and tool parameter, and the
// features with their seeds and segments in FILE vertex ids, so a session reopens exactly.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ui/document/document.h"

namespace meshwire::ui {

inline constexpr int kSessionSchema = 1;

struct Session {
  std::string meshPath;
  std::string meshHash;
  core::FieldOptions fieldOptions;
  ToolSettings tools;
  std::vector<Feature> features;  // mesh vertex ids once resolved against a mesh
  // File ids as stored, before resolving (features[i] seeds/segments hold them until then).
  bool resolved = false;
};

// The document's state as JSON (file ids).
nlohmann::json sessionToJson(const Document& document);
// Parses; features keep FILE ids (resolved = false). Throws core::InvalidArgument naming the
// key on malformed input.
Session sessionFromJson(const nlohmann::json& json);
// Maps file ids to mesh ids of `mesh`; throws core::InvalidArgument on ids out of range or
// segments that are not edge paths of the mesh.
void resolveSession(Session& session, const core::LoadedMesh& mesh);

// Atomic write (temp file + rename); throws core::IoError naming the path.
void saveSession(const Document& document, const std::string& path);
// Reads and parses (unresolved); throws core::IoError / core::InvalidArgument.
Session readSession(const std::string& path);
// Applies parameters and features of a resolved session to a document holding its mesh.
void applySession(Document& document, const Session& session);

// The crash-recovery file: $MESHWIRE_RECOVERY_FILE, else $XDG_STATE_HOME/meshwire/recovery.json,
// else ~/.local/state/meshwire/recovery.json.
std::string recoveryFilePath();

}  // namespace meshwire::ui
