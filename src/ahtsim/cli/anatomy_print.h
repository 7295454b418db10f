#pragma once
// JSON and terminal tables for the anatomy verbs (frames, inertia, build).
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "ahtsim/anatomy/inertia_comparison.h"
#include "ahtsim/io/anatomy_build_file.h"

namespace ahtsim::cli {

nlohmann::json to_json(const anatomy::MassProperties& p);
nlohmann::json to_json(const anatomy::MethodComparison& c);
nlohmann::json to_json(const anatomy::RigidTransform& X);
nlohmann::json to_json(const anatomy::FsuTransform& f);
nlohmann::json frames_json(const anatomy::AnatomyBuild& build);
nlohmann::json build_json(const io::AnatomyBuildResult& result, const std::string& model_path);

void print_comparison_header(std::ostream& out);
void print_comparison_row(std::ostream& out, const std::string& name, const anatomy::MethodComparison& c);
void print_frames(std::ostream& out, const anatomy::AnatomyBuild& build);
void print_bodies(std::ostream& out, const anatomy::AnatomyBuild& build);
void print_scaling(std::ostream& out, const anatomy::AnatomyBuild& build, const anatomy::ScalingResult& s);

/// Writes `j` (pretty, 2 spaces) to `path` atomically.
void write_json_file(const std::string& path, const nlohmann::json& j);

}  // namespace ahtsim::cli
