#pragma once

#include "radio/CrtpMessages.h"

#include <optional>
#include <string>
#include <vector>

namespace swarm::sim {

/// The simulated Crazyflie's parameter subsystem (param_logic.c): a TOC of real firmware
/// parameter names with V2 (16-bit id) TOC, read, write and set-by-name handling.
class OnboardParameters
{
public:
    struct Entry
    {
        std::string group;
        std::string name;
        crtp::ParamValue value; ///< value.type is the TOC type byte
        bool readOnly = false;
    };

    OnboardParameters();

    /// Handles a param-port request. Returns the reply the firmware would queue, or nothing
    /// (a write to a read-only parameter gets no reply at all). writtenId is set when a value
    /// changed, so the firmware can react (stabilizer.stop).
    std::optional<crtp::DownlinkMessage> handle(const crtp::UplinkMessage &request, int &writtenId);

    const Entry *find(const std::string &group, const std::string &name) const;
    const Entry &entry(int id) const { return m_entries.at(static_cast<std::size_t>(id)); }
    int idOf(const std::string &group, const std::string &name) const;
    std::uint32_t tocCrc() const { return m_crc; }
    std::size_t count() const { return m_entries.size(); }

private:
    std::vector<Entry> m_entries;
    std::uint32_t m_crc = 0;
};

} // namespace swarm::sim
