#include "i2c/linux_i2c_bus.hpp"

#include <linux/i2c-dev.h>
#include <linux/i2c.h>

#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

namespace diddy::hw {
namespace {

// What to do about a device that will not open, by the reason.
std::string open_fix(int error, const std::string& device) {
    switch (error) {
        case ENOENT:
            return "I2C is not enabled: run `sudo raspi-config nonint do_i2c 0` (or add dtparam=i2c_arm=on to "
                   "/boot/firmware/config.txt) and reboot; or set bus = \"fake:robot\" to drive the fakes";
        case EACCES:
        case EPERM:
            return "add the user to group i2c (`sudo adduser $USER i2c`, then log in again), or check " + device +
                   "'s permissions";
        default: return "check that " + device + " is an i2c-dev device";
    }
}

int transfer(int fd, i2c_msg* messages, unsigned count) {
    i2c_rdwr_ioctl_data data{messages, count};
    return ::ioctl(fd, I2C_RDWR, &data) < 0 ? errno : 0;
}

}  // namespace

LinuxI2cBus::LinuxI2cBus(std::string device) : device_(std::move(device)) {
    fd_ = ::open(device_.c_str(), O_RDWR | O_CLOEXEC);
    if (fd_ < 0) {
        const int error = errno;
        throw std::runtime_error("cannot open I2C bus " + device_ + ": " + errno_text(error) + "; " +
                                 open_fix(error, device_));
    }
}

LinuxI2cBus::~LinuxI2cBus() {
    if (fd_ >= 0) ::close(fd_);
}

int LinuxI2cBus::write(uint8_t address, std::span<const uint8_t> bytes) {
    i2c_msg message{address, 0, static_cast<__u16>(bytes.size()), const_cast<__u8*>(bytes.data())};
    return transfer(fd_, &message, 1);
}

int LinuxI2cBus::read(uint8_t address, std::span<uint8_t> into) {
    i2c_msg message{address, I2C_M_RD, static_cast<__u16>(into.size()), into.data()};
    return transfer(fd_, &message, 1);
}

int LinuxI2cBus::write_read(uint8_t address, std::span<const uint8_t> bytes, std::span<uint8_t> into) {
    i2c_msg messages[2] = {
        {address, 0, static_cast<__u16>(bytes.size()), const_cast<__u8*>(bytes.data())},
        {address, I2C_M_RD, static_cast<__u16>(into.size()), into.data()},
    };
    return transfer(fd_, messages, 2);
}

}  // namespace diddy::hw
