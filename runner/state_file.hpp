#pragma once
// State files: a settled packing saved at the end of one run and used as the start of others
// (`particles: - state: {file: ...}`), so that a set of load cases does not re-settle its soil.
// Plain text, numbers in their shortest exact form, so a state round-trips bit for bit:
//   # dssi state 2
//   # time <t> thickness <t>
//   # counts particles <n> contacts <n> bonds <n> walls <n> cell <axes>
//   # materials <name>,<name>,...               (the writing scene's)
//   particles
//   material,group,fixed,x,y,theta,vx,vy,omega,radius,mass,inertia
//   ...
//   contacts
//   i,j,tangential,rolling
//   ...
//   bonds
//   i,j,rest_gap,tangential,rolling
//   walls
//   wall,i,tangential,rolling
//   cell                                        (a periodic cell's axes, where it was left)
//   axis,centre,length,strain_rate,servo_response
//   end
// Materials and groups are stored by name; velocities are the leapfrog half-step values;
// positions in a periodic cell are inside it.
//
// A version 2 file proves it is whole: every section present, each with the rows its counts
// line states, and the closing `end`. A short file, a missing section, a non-finite number or an
// index out of range is an error naming the file and line. Version 1 files (no counts, no `end`,
// written before 2026-12-16) stay readable, with a warning that a cut would go unnoticed.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/scene.hpp"
#include "engine/world.hpp"

namespace dssi::runner {

void write_state(const std::filesystem::path& path, const World& w);

// A section of a checkpoint's own, after the state's (runner/checkpoint_file.hpp): its name, its
// column line and its rows. The counts line counts it too.
struct StateSection {
  std::string name, columns;
  std::vector<std::string> rows;
};
// The text of w's state file, with those sections before the closing line.
std::string state_text(const World& w, const std::vector<StateSection>& extra = {});

// An extra section's rows as read: each row's cells and its file:line.
struct StateRow {
  std::string where;
  std::vector<std::string> cells;
};
using StateRows = std::vector<StateRow>;

struct LoadedState {
  std::vector<ParticleSpec> particles;
  std::vector<std::string> materials, groups;  // names, per particle
  std::vector<SavedContact> contacts;           // indices relative to the state's first particle
  std::vector<SavedBond> bonds;
  std::vector<SavedWallContact> walls;          // flat walls' history, by wall name
  std::optional<CellState> cell;                 // a periodic cell's axes (no particle images)
  double thickness = 1;
  std::vector<std::string> warnings;            // for the scene's warnings (version 1 files)
};

// Reads a state file; throws std::runtime_error naming the file and line of a bad entry. The
// sections a checkpoint adds (those its counts line names beyond the five) go to `extra`, if
// given; a plain read checks their counts and skips them, so a checkpoint also starts a scene.
LoadedState read_state(const std::filesystem::path& path, std::map<std::string, StateRows>* extra = nullptr);

}  // namespace dssi::runner
