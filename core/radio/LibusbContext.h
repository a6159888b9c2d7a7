#pragma once

// RAII for libusb-1.0: the context, device lists and error text. Shared by the scanner and the
// transport so every message names the device the same way ("Crazyradio on bus 1 address 5").

#include "util/Result.h"

#include <QString>

#include <memory>

struct libusb_context;
struct libusb_device;

namespace swarm::radio {

/// libusb_error_name and libusb_strerror of a libusb error code: "LIBUSB_ERROR_ACCESS (Access
/// denied (insufficient permissions))".
QString libusbErrorText(int code);

/// "Crazyradio on bus 1 address 5".
QString usbDeviceName(int bus, int address);

/// One libusb_context; libusb_exit when the last owner lets go (transports keep it alive).
class LibusbContext
{
public:
    /// libusb_init; the error carries its reason.
    static Result<std::shared_ptr<LibusbContext>> create();
    ~LibusbContext();
    LibusbContext(const LibusbContext &) = delete;
    LibusbContext &operator=(const LibusbContext &) = delete;

    libusb_context *get() const { return m_context; }

private:
    explicit LibusbContext(libusb_context *context) : m_context(context) {}
    libusb_context *m_context;
};

/// libusb_get_device_list / libusb_free_device_list (unref'ing the devices).
class LibusbDeviceList
{
public:
    static Result<LibusbDeviceList> get(const LibusbContext &context);
    ~LibusbDeviceList();
    LibusbDeviceList(LibusbDeviceList &&other) noexcept;
    LibusbDeviceList &operator=(LibusbDeviceList &&) = delete;
    LibusbDeviceList(const LibusbDeviceList &) = delete;

    std::size_t size() const { return m_size; }
    libusb_device *operator[](std::size_t i) const { return m_devices[i]; }

private:
    LibusbDeviceList(libusb_device **devices, std::size_t size) : m_devices(devices), m_size(size) {}
    libusb_device **m_devices;
    std::size_t m_size;
};

} // namespace swarm::radio
