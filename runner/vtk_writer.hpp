#pragma once
// ParaView output: one VTK PolyData file per frame (vtk/particles_NNNNNN.vtp, and with contacts
// vtk/contacts_NNNNNN.vtp) and a time index (particles.pvd, contacts.pvd) written when the run
// ends, ok or failed: a .pvd under its name lists a whole run. An interrupted run leaves its
// frames without an index (ParaView opens the numbered .vtp files as one series). Every file is
// written atomically.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/world.hpp"

namespace dssi::runner {

class VtkWriter {
 public:
  VtkWriter(std::filesystem::path dir, bool contacts);
  void write_frame(const World& w);
  void write_indexes() const;
  // A resumed run's: the frames the interrupted run wrote up to its checkpoint.
  void resume(std::vector<std::pair<double, std::string>> particles, std::vector<std::pair<double, std::string>> contacts) {
    particle_frames_ = std::move(particles);
    contact_frames_ = std::move(contacts);
  }
  [[nodiscard]] const std::vector<std::pair<double, std::string>>& particle_frames() const { return particle_frames_; }
  [[nodiscard]] const std::vector<std::pair<double, std::string>>& contact_frames() const { return contact_frames_; }

 private:
  void write_index(const std::string& stem, const std::vector<std::pair<double, std::string>>& frames) const;

  std::filesystem::path dir_;
  bool contacts_;
  std::vector<std::pair<double, std::string>> particle_frames_, contact_frames_;
};

}  // namespace dssi::runner
