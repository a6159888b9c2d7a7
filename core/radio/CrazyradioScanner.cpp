#include "radio/CrazyradioScanner.h"

#include "radio/CrazyradioFirmware.h"
#include "radio/CrazyradioProtocol.h"
#include "radio/LibusbContext.h"
#include "radio/RadioLogging.h"

#include <QFileInfo>

#include <libusb.h>

#include <array>
#include <atomic>

namespace swarm::radio {

namespace {

QString udevAdvice()
{
    return QStringLiteral("install the udev rules: sudo cp %1 /etc/udev/rules.d/ (or %2 from the package), "
                          "sudo udevadm control --reload-rules, add yourself to the plugdev group and replug the dongle")
        .arg(QLatin1String(kUdevRulesSource), QLatin1String(kUdevRulesInstalled));
}

QString openProblem(int code)
{
    switch (code) {
    case LIBUSB_ERROR_ACCESS:
        return QStringLiteral("permission denied (%1); %2").arg(libusbErrorText(code), udevAdvice());
    case LIBUSB_ERROR_BUSY:
        return QStringLiteral("in use by another program (%1)").arg(libusbErrorText(code));
    case LIBUSB_ERROR_NO_DEVICE:
        return QStringLiteral("unplugged during the scan (%1)").arg(libusbErrorText(code));
    default:
        return libusbErrorText(code);
    }
}

/// Opens the device to read its serial and claims interface 0 for a moment, which is what the
/// driver will need: a dongle another program holds shows up as busy rather than failing later.
void probe(libusb_device *device, const libusb_device_descriptor &descriptor, CrazyradioInfo &info)
{
    libusb_device_handle *handle = nullptr;
    if (const int rc = libusb_open(device, &handle); rc != LIBUSB_SUCCESS) {
        info.problem = QStringLiteral("cannot open: ") + openProblem(rc);
        return;
    }
    if (descriptor.iSerialNumber != 0) {
        std::array<unsigned char, 64> serial{};
        const int n = libusb_get_string_descriptor_ascii(handle, descriptor.iSerialNumber, serial.data(),
                                                         static_cast<int>(serial.size()));
        if (n > 0)
            info.serial = QString::fromLatin1(reinterpret_cast<const char *>(serial.data()), n);
        else
            qCDebug(lcRadio) << usbDeviceName(info.bus, info.address) << "serial not readable:" << libusbErrorText(n);
    }
    if (info.bootloader) {
        info.accessible = true;
        info.problem = QStringLiteral("in the Nordic bootloader (1915:0101), not radio firmware; flash it "
                                      "(cfloader) or replug it");
    } else if (const int rc = libusb_claim_interface(handle, kInterfaceNumber); rc != LIBUSB_SUCCESS) {
        info.problem = QStringLiteral("cannot claim interface 0: ") + openProblem(rc);
    } else {
        libusb_release_interface(handle, kInterfaceNumber);
        info.accessible = true;
        const CrazyradioFirmware firmware = CrazyradioFirmware::fromBcdDevice(descriptor.bcdDevice);
        if (!firmware.usable())
            info.problem = QStringLiteral("firmware %1 is too old (cflib refuses below 0.3); flash a newer one")
                               .arg(firmware.text);
    }
    libusb_close(handle);
}

bool hasUsbBuses()
{
    return QFileInfo::exists(QStringLiteral("/dev/bus/usb")) || QFileInfo::exists(QStringLiteral("/sys/bus/usb"));
}

} // namespace

Result<CrazyradioScan> scanCrazyradiosWithNote()
{
    CrazyradioScan scan;
    auto context = LibusbContext::create();
    if (!context) {
        // In a container without /dev/bus/usb libusb may fail to start; there is nothing to find
        // then, which is the same answer as a machine without a dongle.
        if (!hasUsbBuses()) {
            scan.note = QStringLiteral("no USB bus visible (/dev/bus/usb is missing): %1").arg(context.error().toString());
            qCDebug(lcRadio) << "Crazyradio scan:" << scan.note;
            return scan;
        }
        return context.error();
    }
    if (!hasUsbBuses()) {
        scan.note = QStringLiteral("no USB bus visible (/dev/bus/usb is missing)");
        qCDebug(lcRadio) << "Crazyradio scan:" << scan.note;
    }
    auto list = LibusbDeviceList::get(*context.value());
    if (!list)
        return list.error();
    for (std::size_t i = 0; i < list.value().size(); ++i) {
        libusb_device *device = list.value()[i];
        libusb_device_descriptor descriptor{};
        if (libusb_get_device_descriptor(device, &descriptor) != LIBUSB_SUCCESS)
            continue; // cannot be ours if we cannot tell what it is; libusb caches these anyway
        if (descriptor.idVendor != kCrazyradioVendorId)
            continue;
        if (descriptor.idProduct != kCrazyradioProductId && descriptor.idProduct != kCrazyradioBootloaderProductId)
            continue;
        CrazyradioInfo info;
        info.bus = libusb_get_bus_number(device);
        info.address = libusb_get_device_address(device);
        info.bootloader = descriptor.idProduct == kCrazyradioBootloaderProductId;
        info.bcdDevice = descriptor.bcdDevice;
        const CrazyradioFirmware firmware = CrazyradioFirmware::fromBcdDevice(descriptor.bcdDevice);
        info.firmware = firmware.text;
        info.firmwareDetails = info.bootloader ? QStringLiteral("%1 (bootloader)").arg(firmware.text) : firmware.describe();
        probe(device, descriptor, info);
        qCDebug(lcRadio) << usbDeviceName(info.bus, info.address) << "firmware" << info.firmwareDetails
                         << (info.accessible ? "accessible" : "not accessible") << info.problem;
        scan.radios.push_back(std::move(info));
    }
    return scan;
}

Result<std::vector<CrazyradioInfo>> scanCrazyradios()
{
    auto scan = scanCrazyradiosWithNote();
    if (!scan)
        return scan.error();
    // The caller does not see the note, so it is logged, once per process: a GUI may scan often.
    static std::atomic<bool> noted{false};
    if (!scan.value().note.isEmpty() && !noted.exchange(true))
        qCInfo(lcRadio).noquote() << "Crazyradio scan:" << scan.value().note;
    return std::move(scan).value().radios;
}

} // namespace swarm::radio
