#include "drivers/can/socketcan_transport.h"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>

namespace moth::drivers::can {

static_assert(kEffFlag == CAN_EFF_FLAG && kRtrFlag == CAN_RTR_FLAG && kErrFlag == CAN_ERR_FLAG &&
              kInvFilter == CAN_INV_FILTER);
static_assert(sizeof(CanFilter) == sizeof(can_filter), "CanFilter is passed as can_filter[]");

namespace {

// Room for the two control messages a received frame carries: its timestamp and the socket's
// running drop count.
constexpr std::size_t kControlBytes =
    CMSG_SPACE(sizeof(struct timespec)) + CMSG_SPACE(sizeof(std::uint32_t));
struct alignas(cmsghdr) ControlSpace {
  unsigned char bytes[kControlBytes];
};

[[noreturn]] void fail(const std::string& interface, const std::string& what, int error_number) {
  throw CanOpenError(
      "CAN interface '" + interface + "': " + what + ": " + std::strerror(error_number),
      error_number);
}

template <typename T>
void set_option(int fd, int level, int name, const T* value, std::size_t bytes,
                const std::string& interface, const char* what) {
  if (::setsockopt(fd, level, name, value, static_cast<socklen_t>(bytes)) != 0) {
    fail(interface, what, errno);
  }
}

std::size_t to_kernel(const CanFrame& frame, canfd_frame& out) {
  std::memset(&out, 0, sizeof(out));
  out.can_id = socketcan_id(frame);
  out.len = frame.len;
  std::memcpy(out.data, frame.data.data(), frame.len);
  if (!frame.fd) return CAN_MTU;
  out.flags = static_cast<std::uint8_t>(CANFD_FDF | (frame.bit_rate_switch ? CANFD_BRS : 0) |
                                        (frame.error_passive ? CANFD_ESI : 0));
  return CANFD_MTU;
}

void from_kernel(const canfd_frame& in, bool fd, CanFrame& out) {
  out = CanFrame{};
  out.extended = (in.can_id & CAN_EFF_FLAG) != 0;
  out.error = (in.can_id & CAN_ERR_FLAG) != 0;
  out.remote = !fd && (in.can_id & CAN_RTR_FLAG) != 0;
  out.id = in.can_id & (out.error ? CAN_ERR_MASK : out.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  out.fd = fd;
  out.len = std::min<std::uint8_t>(in.len, fd ? CANFD_MAX_DLEN : CAN_MAX_DLEN);
  if (fd) {
    out.bit_rate_switch = (in.flags & CANFD_BRS) != 0;
    out.error_passive = (in.flags & CANFD_ESI) != 0;
  }
  std::memcpy(out.data.data(), in.data, out.len);
}

}  // namespace

std::uint32_t default_error_mask() { return CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED; }

struct SocketCanTransport::Buffers {
  explicit Buffers(std::size_t n) : frames(n), iov(n), msgs(n), control(n) {}
  std::vector<canfd_frame> frames;
  std::vector<iovec> iov;
  std::vector<mmsghdr> msgs;
  std::vector<ControlSpace> control;
};

SocketCanTransport::SocketCanTransport(const SocketCanOptions& options)
    : fd_frames_(options.fd_frames),
      buffers_(std::make_unique<Buffers>(std::max<std::size_t>(1, options.batch_frames))) {
  const std::string& name = options.interface;
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) {
    const int error_number = errno;
    if (error_number == EAFNOSUPPORT || error_number == EPROTONOSUPPORT) {
      throw CanOpenError(
          "this kernel has no SocketCAN (PF_CAN) support; run the vcan tests inside "
          "tools/vcan-run",
          error_number);
    }
    fail(name, "socket(PF_CAN, SOCK_RAW, CAN_RAW)", error_number);
  }
  try {
    interface_index_ =
        name.size() < IFNAMSIZ ? static_cast<int>(::if_nametoindex(name.c_str())) : 0;
    if (interface_index_ == 0) throw CanOpenError("no CAN interface '" + name + "'", ENODEV);

    set_option(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, options.filters.data(),
               options.filters.size() * sizeof(CanFilter), name, "CAN_RAW_FILTER");
    const can_err_mask_t error_mask = options.error_mask & CAN_ERR_MASK;
    set_option(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &error_mask, sizeof(error_mask), name,
               "CAN_RAW_ERR_FILTER");
    const int on = 1;
    if (options.fd_frames) {
      set_option(fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof(on), name, "CAN_RAW_FD_FRAMES");
    }
    if (options.receive_own_messages) {
      set_option(fd_, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &on, sizeof(on), name,
                 "CAN_RAW_RECV_OWN_MSGS");
    }
    if (options.send_buffer_bytes > 0) {
      set_option(fd_, SOL_SOCKET, SO_SNDBUF, &options.send_buffer_bytes, sizeof(int), name,
                 "SO_SNDBUF");
    }
    if (options.receive_buffer_bytes > 0) {
      set_option(fd_, SOL_SOCKET, SO_RCVBUF, &options.receive_buffer_bytes, sizeof(int), name,
                 "SO_RCVBUF");
    }
    set_option(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof(on), name, "SO_TIMESTAMPNS");
    set_option(fd_, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof(on), name, "SO_RXQ_OVFL");

    sockaddr_can address{};
    address.can_family = AF_CAN;
    address.can_ifindex = interface_index_;
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
      if (errno == ENODEV) throw CanOpenError("'" + name + "' is not a CAN interface", ENODEV);
      fail(name, "bind", errno);
    }
    if (options.fd_frames) {
      ifreq request{};
      std::memcpy(request.ifr_name, name.c_str(), name.size() + 1);
      if (::ioctl(fd_, SIOCGIFMTU, &request) != 0) fail(name, "SIOCGIFMTU", errno);
      if (request.ifr_mtu != static_cast<int>(CANFD_MTU)) {
        throw CanOpenError("CAN interface '" + name + "' does not carry CAN FD (MTU " +
                               std::to_string(request.ifr_mtu) + ", expected " +
                               std::to_string(CANFD_MTU) + ")",
                           EINVAL);
      }
    }
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

SocketCanTransport::~SocketCanTransport() {
  if (fd_ >= 0) ::close(fd_);
}

IoResult SocketCanTransport::send(std::span<const CanFrame> frames) noexcept {
  Buffers& b = *buffers_;
  IoResult result;
  while (result.count < frames.size() && result.status == CanStatus::kOk) {
    const std::size_t chunk = std::min(b.msgs.size(), frames.size() - result.count);
    std::size_t ready = 0;
    for (; ready < chunk; ++ready) {
      const CanFrame& frame = frames[result.count + ready];
      if (!is_valid(frame) || (frame.fd && !fd_frames_)) {
        result.status = CanStatus::kInvalidFrame;
        break;
      }
      b.iov[ready] = {&b.frames[ready], to_kernel(frame, b.frames[ready])};
      b.msgs[ready] = mmsghdr{};
      b.msgs[ready].msg_hdr.msg_iov = &b.iov[ready];
      b.msgs[ready].msg_hdr.msg_iovlen = 1;
    }
    // sendmmsg stops at the first frame the kernel refuses and reports the error on the call
    // after, so call again until every ready frame is sent or an error comes back.
    std::size_t done = 0;
    while (done < ready) {
      const int sent =
          ::sendmmsg(fd_, &b.msgs[done], static_cast<unsigned>(ready - done), MSG_DONTWAIT);
      if (sent >= 0) {
        done += static_cast<std::size_t>(sent);
        continue;
      }
      if (errno == EINTR) continue;
      last_errno_ = errno;
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS) {
        ++counters_.send_queue_full;
        result.status = CanStatus::kQueueFull;
      } else {
        ++counters_.io_errors;
        result.status = CanStatus::kIoError;
      }
      break;
    }
    result.count += done;
    if (done < ready) break;
  }
  counters_.frames_sent += result.count;
  counters_.send_dropped += frames.size() - result.count;
  return result;
}

IoResult SocketCanTransport::receive(std::span<CanFrame> out) noexcept {
  Buffers& b = *buffers_;
  IoResult result;
  while (result.count < out.size()) {
    const std::size_t chunk = std::min(b.msgs.size(), out.size() - result.count);
    for (std::size_t i = 0; i < chunk; ++i) {
      b.iov[i] = {&b.frames[i], sizeof(canfd_frame)};
      b.msgs[i] = mmsghdr{};
      b.msgs[i].msg_hdr.msg_iov = &b.iov[i];
      b.msgs[i].msg_hdr.msg_iovlen = 1;
      b.msgs[i].msg_hdr.msg_control = b.control[i].bytes;
      b.msgs[i].msg_hdr.msg_controllen = sizeof(b.control[i].bytes);
    }
    const int got =
        ::recvmmsg(fd_, b.msgs.data(), static_cast<unsigned>(chunk), MSG_DONTWAIT, nullptr);
    if (got < 0) {
      if (errno == EINTR) continue;
      if (errno != EAGAIN && errno != EWOULDBLOCK) {
        last_errno_ = errno;
        ++counters_.io_errors;
        result.status = CanStatus::kIoError;
      }
      break;
    }
    for (int i = 0; i < got; ++i) {
      const msghdr& header = b.msgs[i].msg_hdr;
      const unsigned bytes = b.msgs[i].msg_len;
      if (bytes != CAN_MTU && bytes != CANFD_MTU) {  // not a frame: count it, never pass it on
        ++counters_.io_errors;
        continue;
      }
      CanFrame& frame = out[result.count++];
      from_kernel(b.frames[i], bytes == CANFD_MTU, frame);
      frame.interface_index = interface_index_;
      for (cmsghdr* c = CMSG_FIRSTHDR(&header); c != nullptr;
           c = CMSG_NXTHDR(const_cast<msghdr*>(&header), c)) {
        if (c->cmsg_level != SOL_SOCKET) continue;
        if (c->cmsg_type == SO_TIMESTAMPNS) {
          timespec stamp{};
          std::memcpy(&stamp, CMSG_DATA(c), sizeof(stamp));
          frame.receive_time_ns = std::int64_t{stamp.tv_sec} * 1'000'000'000 + stamp.tv_nsec;
        } else if (c->cmsg_type == SO_RXQ_OVFL) {
          std::uint32_t total = 0;
          std::memcpy(&total, CMSG_DATA(c), sizeof(total));
          counters_.receive_dropped += total - last_overflow_;  // wraps like the kernel's count
          last_overflow_ = total;
        }
      }
      decode_error_frame(frame, counters_);
    }
    counters_.frames_received += static_cast<std::size_t>(got);
    if (static_cast<std::size_t>(got) < chunk) break;
  }
  return result;
}

}  // namespace moth::drivers::can
