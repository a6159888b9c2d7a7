// Log TOC cache files (core/radio/TocCache.cpp): a file in ~/.cache is outside bytes too (another
// program, a crash, a full disk). The input's first two bytes are the drone's TOC size, the rest the
// file of the drone's CRC. A file read() accepts must be written by store() and read back the same.

#include "radio/TocCache.h"

#include "FuzzInput.h"

#include <QDir>
#include <QFile>
#include <QLoggingCategory>
#include <QTemporaryDir>

#include <cstdlib>

namespace {

constexpr std::uint32_t kCrc = 0x8F1A22C3;

} // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    QLoggingCategory::setFilterRules(QStringLiteral("swarm.*=false"));
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace swarm::radio;
    static const QTemporaryDir folder;
    static const TocCache fuzzed(folder.filePath(QStringLiteral("fuzzed")));
    static const TocCache rewritten(folder.filePath(QStringLiteral("rewritten")));
    static const bool made = QDir().mkpath(fuzzed.directory());
    if (!made)
        std::abort();

    swarm::fuzz::FuzzInput in(data, size);
    const auto count = static_cast<std::uint16_t>(in.byte() | in.byte() << 8);
    const std::span<const std::uint8_t> file = in.rest();
    QFile out(fuzzed.fileFor(kCrc));
    if (!out.open(QIODevice::WriteOnly | QIODevice::Truncate)
        || out.write(reinterpret_cast<const char *>(file.data()), static_cast<qint64>(file.size()))
            != static_cast<qint64>(file.size()))
        std::abort();
    out.close();

    const auto toc = fuzzed.read(kCrc, count);
    if (!toc)
        return 0;
    if (!rewritten.store(toc.value()))
        std::abort();
    const auto again = rewritten.read(kCrc, count);
    if (!again || again.value().items != toc.value().items)
        std::abort();
    return 0;
}
