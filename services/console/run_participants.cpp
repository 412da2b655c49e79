#include "run_participants.hpp"

#include <algorithm>
#include <stdexcept>

#include "topology/topology.hpp"

namespace despin::console {

bool is_run_process(std::string_view name) {
  if (name == "despin" || name == "despin-console") return false;
  for (const auto& p : topology::despin_topology().process())
    if (p.name() == name) return true;
  return false;
}

RunParticipants::RunParticipants(dds_entity_t participant)
    : reader_(dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr)) {
  if (reader_ < 0)
    throw std::runtime_error(std::string("DCPSParticipant reader: ") + dds_strretcode(reader_));
}

std::vector<std::string> RunParticipants::alive() const {
  constexpr int kMax = 64;
  void* samples[kMax] = {};
  dds_sample_info_t infos[kMax];
  const dds_return_t n = dds_read_mask(reader_, samples, infos, kMax, kMax,
                                       DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ALIVE_INSTANCE_STATE);
  std::vector<std::string> names;
  for (dds_return_t i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    const auto* p = static_cast<const dds_builtintopic_participant_t*>(samples[i]);
    char* name = nullptr;
    if (p->qos && dds_qget_entity_name(p->qos, &name) && name) {
      if (is_run_process(name)) names.emplace_back(name);
      dds_free(name);
    }
  }
  if (n > 0) dds_return_loan(reader_, samples, n);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace despin::console
