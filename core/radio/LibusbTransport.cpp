#include "radio/LibusbTransport.h"

#include <libusb.h>

#include <algorithm>
#include <limits>

namespace swarm::radio {

namespace {

unsigned int timeoutMs(std::chrono::milliseconds timeout)
{
    // libusb takes unsigned milliseconds, 0 meaning "wait forever", which a radio thread never
    // wants: at least 1 ms.
    const auto ms = std::clamp<std::chrono::milliseconds::rep>(timeout.count(), 1,
        std::numeric_limits<int>::max());
    return static_cast<unsigned int>(ms);
}

QString requestName(const UsbSetup &setup)
{
    return QStringLiteral("control request 0x%1 (bmRequestType 0x%2, wValue %3)")
        .arg(setup.request, 2, 16, QLatin1Char('0'))
        .arg(setup.requestType, 2, 16, QLatin1Char('0'))
        .arg(setup.value);
}

} // namespace

Result<std::unique_ptr<LibusbTransport>> LibusbTransport::open(std::shared_ptr<LibusbContext> context, int bus,
                                                               int address)
{
    const QString name = usbDeviceName(bus, address);
    auto list = LibusbDeviceList::get(*context);
    if (!list)
        return list.error();
    libusb_device *device = nullptr;
    for (std::size_t i = 0; i < list.value().size(); ++i) {
        libusb_device *candidate = list.value()[i];
        if (libusb_get_bus_number(candidate) == bus && libusb_get_device_address(candidate) == address)
            device = candidate;
    }
    if (!device)
        return makeError(name, QStringLiteral("no such USB device (unplugged?)"));

    libusb_device_descriptor descriptor{};
    if (const int rc = libusb_get_device_descriptor(device, &descriptor); rc != LIBUSB_SUCCESS)
        return makeError(name, QStringLiteral("device descriptor: ") + libusbErrorText(rc));
    if (descriptor.idVendor != kCrazyradioVendorId || descriptor.idProduct != kCrazyradioProductId)
        return makeError(name, QStringLiteral("is %1:%2, not a Crazyradio (1915:7777)")
                                   .arg(descriptor.idVendor, 4, 16, QLatin1Char('0'))
                                   .arg(descriptor.idProduct, 4, 16, QLatin1Char('0')));

    libusb_device_handle *handle = nullptr;
    if (const int rc = libusb_open(device, &handle); rc != LIBUSB_SUCCESS)
        return makeError(name, QStringLiteral("open: ") + libusbErrorText(rc));
    // From here the transport owns the handle: its destructor releases and closes it.
    std::unique_ptr<LibusbTransport> transport(new LibusbTransport(std::move(context), handle, name,
                                                                   descriptor.bcdDevice));
    // One configuration, value 1 (usbDescriptor.c; cflib sets it). Setting the active configuration
    // again makes the device reset its endpoints, so only set it when it differs.
    int active = 0;
    if (const int rc = libusb_get_configuration(handle, &active); rc != LIBUSB_SUCCESS)
        return transport->error(QStringLiteral("get configuration"), rc);
    if (active != kConfigurationValue) {
        if (const int rc = libusb_set_configuration(handle, kConfigurationValue); rc != LIBUSB_SUCCESS)
            return transport->error(QStringLiteral("set configuration 1"), rc);
    }
    if (const int rc = libusb_claim_interface(handle, kInterfaceNumber); rc != LIBUSB_SUCCESS) {
        libusb_close(handle);
        transport->m_handle = nullptr;
        return makeError(name, QStringLiteral("claim interface 0: %1%2").arg(libusbErrorText(rc),
            rc == LIBUSB_ERROR_BUSY ? QStringLiteral("; is another program using the dongle?") : QString()));
    }
    return transport;
}

LibusbTransport::LibusbTransport(std::shared_ptr<LibusbContext> context, libusb_device_handle *handle, QString name,
                                 std::uint16_t bcdDevice)
    : m_context(std::move(context)), m_handle(handle), m_name(std::move(name)), m_bcdDevice(bcdDevice)
{
}

LibusbTransport::~LibusbTransport()
{
    if (!m_handle)
        return;
    // Fails harmlessly when the interface was never claimed or the device is gone.
    libusb_release_interface(m_handle, kInterfaceNumber);
    libusb_close(m_handle);
}

Error LibusbTransport::error(const QString &step, int code) const
{
    return makeError(m_name, step + QStringLiteral(": ") + libusbErrorText(code));
}

Status LibusbTransport::controlOut(const UsbSetup &setup, std::chrono::milliseconds timeout)
{
    const auto data = setup.dataStage();
    // libusb wants a mutable pointer even for OUT; it does not write through it.
    const int rc = libusb_control_transfer(m_handle, setup.requestType, setup.request, setup.value, setup.index,
        const_cast<unsigned char *>(data.data()), static_cast<std::uint16_t>(data.size()), timeoutMs(timeout));
    if (rc < 0)
        return error(requestName(setup), rc);
    if (static_cast<std::size_t>(rc) != data.size())
        return makeError(m_name, requestName(setup)
            + QStringLiteral(": sent %1 of %2 data bytes").arg(rc).arg(data.size()));
    return Done{};
}

Result<std::size_t> LibusbTransport::controlIn(const UsbSetup &setup, std::span<std::uint8_t> buffer,
                                               std::chrono::milliseconds timeout)
{
    const int rc = libusb_control_transfer(m_handle, setup.requestType, setup.request, setup.value, setup.index,
        buffer.data(), static_cast<std::uint16_t>(std::min<std::size_t>(buffer.size(), 0xFFFF)), timeoutMs(timeout));
    if (rc < 0)
        return error(requestName(setup), rc);
    return static_cast<std::size_t>(rc);
}

Result<std::size_t> LibusbTransport::bulkOut(std::uint8_t endpoint, std::span<const std::uint8_t> bytes,
                                             std::chrono::milliseconds timeout)
{
    int transferred = 0;
    const int rc = libusb_bulk_transfer(m_handle, endpoint, const_cast<unsigned char *>(bytes.data()),
        static_cast<int>(bytes.size()), &transferred, timeoutMs(timeout));
    if (rc < 0)
        return error(QStringLiteral("bulk OUT 0x%1").arg(endpoint, 2, 16, QLatin1Char('0')), rc);
    return static_cast<std::size_t>(transferred);
}

Result<std::size_t> LibusbTransport::bulkIn(std::uint8_t endpoint, std::span<std::uint8_t> buffer,
                                            std::chrono::milliseconds timeout)
{
    int transferred = 0;
    const int rc = libusb_bulk_transfer(m_handle, endpoint, buffer.data(), static_cast<int>(buffer.size()),
        &transferred, timeoutMs(timeout));
    if (rc < 0)
        return error(QStringLiteral("bulk IN 0x%1").arg(endpoint, 2, 16, QLatin1Char('0')), rc);
    return static_cast<std::size_t>(transferred);
}

} // namespace swarm::radio
