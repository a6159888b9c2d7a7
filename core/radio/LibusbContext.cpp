#include "radio/LibusbContext.h"

#include <libusb.h>

namespace swarm::radio {

QString libusbErrorText(int code)
{
    const auto error = static_cast<libusb_error>(code);
    return QStringLiteral("%1 (%2)").arg(QLatin1String(libusb_error_name(code)), QString::fromUtf8(libusb_strerror(error)));
}

QString usbDeviceName(int bus, int address)
{
    return QStringLiteral("Crazyradio on bus %1 address %2").arg(bus).arg(address);
}

Result<std::shared_ptr<LibusbContext>> LibusbContext::create()
{
    libusb_context *context = nullptr;
    if (const int rc = libusb_init(&context); rc != LIBUSB_SUCCESS)
        return makeError(QStringLiteral("libusb_init"), libusbErrorText(rc));
    return std::shared_ptr<LibusbContext>(new LibusbContext(context));
}

LibusbContext::~LibusbContext()
{
    libusb_exit(m_context);
}

Result<LibusbDeviceList> LibusbDeviceList::get(const LibusbContext &context)
{
    libusb_device **devices = nullptr;
    const ssize_t count = libusb_get_device_list(context.get(), &devices);
    if (count < 0)
        return makeError(QStringLiteral("libusb_get_device_list"), libusbErrorText(static_cast<int>(count)));
    return LibusbDeviceList(devices, static_cast<std::size_t>(count));
}

LibusbDeviceList::~LibusbDeviceList()
{
    if (m_devices)
        libusb_free_device_list(m_devices, 1);
}

LibusbDeviceList::LibusbDeviceList(LibusbDeviceList &&other) noexcept
    : m_devices(other.m_devices), m_size(other.m_size)
{
    other.m_devices = nullptr;
    other.m_size = 0;
}

} // namespace swarm::radio
