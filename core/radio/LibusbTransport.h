#pragma once

#include "radio/LibusbContext.h"
#include "radio/UsbTransport.h"

#include <memory>

struct libusb_device_handle;

namespace swarm::radio {

/// A Crazyradio opened through libusb-1.0 (crazyradio-firmware firmware/src/usbDescriptor.c):
/// configuration 1, interface 0 claimed for as long as the object lives; released and closed in the
/// destructor.
class LibusbTransport final : public UsbTransport
{
public:
    /// Opens the device at bus/address, selects configuration 1 (only if another one is active:
    /// setting it again would reset the device) and claims interface 0. Errors name the device
    /// and the step: "Crazyradio on bus 1 address 5: claim interface 0: LIBUSB_ERROR_BUSY (...)".
    static Result<std::unique_ptr<LibusbTransport>> open(std::shared_ptr<LibusbContext> context, int bus, int address);
    ~LibusbTransport() override;
    LibusbTransport(const LibusbTransport &) = delete;
    LibusbTransport &operator=(const LibusbTransport &) = delete;

    QString deviceName() const override { return m_name; }
    std::uint16_t deviceVersion() const override { return m_bcdDevice; }
    Status controlOut(const UsbSetup &setup, std::chrono::milliseconds timeout) override;
    Result<std::size_t> controlIn(const UsbSetup &setup, std::span<std::uint8_t> buffer,
                                  std::chrono::milliseconds timeout) override;
    Result<std::size_t> bulkOut(std::uint8_t endpoint, std::span<const std::uint8_t> bytes,
                                std::chrono::milliseconds timeout) override;
    Result<std::size_t> bulkIn(std::uint8_t endpoint, std::span<std::uint8_t> buffer,
                               std::chrono::milliseconds timeout) override;

private:
    LibusbTransport(std::shared_ptr<LibusbContext> context, libusb_device_handle *handle, QString name,
                    std::uint16_t bcdDevice);
    Error error(const QString &step, int code) const;

    std::shared_ptr<LibusbContext> m_context; // outlives m_handle
    libusb_device_handle *m_handle;
    QString m_name;
    std::uint16_t m_bcdDevice;
};

} // namespace swarm::radio
