// The ground side of the Crazyflie log subsystem (core/radio/TelemetryClient*.cpp, TelemetryBlock,
// LogVariableType, SupervisorInfo) against a drone the fuzzer plays. Each step the client may hand
// out a request; then one input record says what reaches it:
//   op 0: a raw downlink packet: a length byte (1..31 used), then the packet's bytes;
//   op 1: the well-formed answer to the latest request, its fields from the input: the TOC size
//         (info), the log type byte and which variable an item is (pm.vbat, supervisor.info,
//         pm.state or another), a control reply's error code;
//   op 2: LogData for the client's block, exactly as many value bytes as its layout needs;
//   op 3: a second passes without an answer (resend, then give up).
// The TOC types come from the input as well as the value bytes, so a drone that declares
// supervisor.info a float and sends 1e30 is reachable in a few steps. Every decoded sample is
// also read as the engine reads it (SupervisorInfo). No TOC cache: fuzz_toc_cache reads its files.

#include "radio/CrtpMessages.h"
#include "radio/CrtpWireIds.h"
#include "radio/SupervisorInfo.h"
#include "radio/TelemetryClient.h"

#include "FuzzInput.h"

#include <QLoggingCategory>

#include <array>
#include <optional>

namespace {

using namespace swarm;
using namespace swarm::crtp::detail;

struct Variable
{
    const char *group;
    const char *name;
};
constexpr std::array<Variable, 4> kVariables{
    {{"pm", "vbat"}, {"supervisor", "info"}, {"pm", "state"}, {"stabilizer", "roll"}}};
constexpr std::uint32_t kTocCrc = 0x8F1A22C3;

// The drone's answer to request, shaped by the input.
std::optional<crtp::Packet> answer(const crtp::Packet &request, fuzz::FuzzInput &in, std::uint8_t blockId)
{
    const std::span<const std::uint8_t> payload = request.payload();
    if (request.port() != crtp::Port::Log || payload.empty())
        return std::nullopt;
    if (request.channel() == logging::kControlChannel) {
        const std::uint8_t code = in.byte();
        return crtp::encode(crtp::DownlinkMessage{
            crtp::LogControlReply{.command = payload[0],
                                  .blockId = blockId,
                                  .errorCode = static_cast<std::uint8_t>(code < 0xE0 ? 0 : code & 0x1F)}});
    }
    if (request.channel() != toc::kChannel)
        return std::nullopt;
    if (payload[0] == toc::kGetInfoV2) {
        return crtp::encode(crtp::DownlinkMessage{crtp::TocInfoReply{.port = crtp::Port::Log,
                                                                     .count = static_cast<std::uint16_t>(in.byte() % 9),
                                                                     .crc = kTocCrc,
                                                                     .maxBlocks = 16,
                                                                     .maxOps = 128}});
    }
    if (payload[0] == toc::kGetItemV2 && payload.size() >= 3) {
        const std::uint8_t type = in.byte();
        const Variable &variable = kVariables[in.byte() % kVariables.size()];
        return crtp::encode(
            crtp::DownlinkMessage{crtp::TocItemReply{.port = crtp::Port::Log,
                                                     .id = static_cast<std::uint16_t>(payload[1] | payload[2] << 8),
                                                     .type = type,
                                                     .group = variable.group,
                                                     .name = variable.name}});
    }
    return std::nullopt;
}

crtp::Packet logData(const radio::TelemetryClient &client, fuzz::FuzzInput &in)
{
    crtp::LogData data{.blockId = client.settings().blockId, .timestampMs = 0};
    data.timestampMs = in.byte() | static_cast<std::uint32_t>(in.byte()) << 8;
    data.size = static_cast<std::uint8_t>(std::min<std::size_t>(client.block().valueBytes(), data.values.size()));
    const std::span<const std::uint8_t> values = in.bytes(data.size);
    std::copy(values.begin(), values.end(), data.values.begin());
    return crtp::encode(crtp::DownlinkMessage{data});
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    // Every rejected sample logs a warning; at thousands of inputs a second they would drown the
    // fuzzer's own output.
    QLoggingCategory::setFilterRules(QStringLiteral("swarm.*=false"));
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    fuzz::FuzzInput in(data, size);
    radio::TelemetryClient client(0);
    crtp::Packet lastRequest;
    double t = 0.0;
    for (int step = 0; step < 64 && !in.empty(); ++step) {
        if (const std::optional<crtp::Packet> request = client.nextRequest(t))
            lastRequest = *request;
        switch (in.byte() % 4) {
        case 0: {
            const std::size_t length = 1 + in.byte() % crtp::kMaxPacket;
            if (const auto packet = crtp::Packet::fromBytes(in.bytes(length)))
                client.handleReply(packet.value(), t);
            break;
        }
        case 1:
            if (const std::optional<crtp::Packet> reply = answer(lastRequest, in, client.settings().blockId))
                client.handleReply(*reply, t);
            break;
        case 2: client.handleReply(logData(client, in), t); break;
        case 3: t += 1.0; break;
        }
        const radio::Telemetry &telemetry = client.telemetry();
        if (telemetry.valid)
            (void)radio::SupervisorInfo(telemetry.supervisorState, telemetry.supervisorBits).summaryText();
        t += 0.01;
    }
    return 0;
}
