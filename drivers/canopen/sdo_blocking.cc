#include "drivers/canopen/sdo_blocking.h"

#include <array>
#include <cstdio>

#include "drivers/canopen/sdo_abort.h"

namespace moth::drivers::canopen {

void send_or_throw(can::Transport& transport, const can::CanFrame& frame, const char* what) {
  const can::IoResult result = transport.send({&frame, 1});
  if (result.count != 1) {
    char text[160];
    std::snprintf(text, sizeof(text), "%s: the CAN transport refused the frame 0x%03X (%s)", what,
                  frame.id,
                  result.status == can::CanStatus::kQueueFull      ? "transmit queue full"
                  : result.status == can::CanStatus::kInvalidFrame ? "invalid frame"
                                                                   : "I/O error");
    throw std::runtime_error(text);
  }
}

void drain(can::Transport& transport, const FrameSink& sink) {
  std::array<can::CanFrame, 32> frames{};
  for (;;) {
    const can::IoResult got = transport.receive(frames);
    for (std::size_t i = 0; i < got.count; ++i) {
      if (sink) sink(frames[i]);
    }
    if (got.count < frames.size()) return;
  }
}

namespace {
void run(SdoLink& link, SdoClient& client, const can::CanFrame& request) {
  send_or_throw(link.transport, request, "SDO request");
  const FrameSink sink = [&](const can::CanFrame& frame) {
    if (!client.on_frame(frame) && link.other) link.other(frame);
  };
  for (;;) {
    drain(link.transport, sink);
    const SdoState state = client.poll(link.pump.now_ns());
    if (state == SdoState::kDone) return;
    if (state == SdoState::kAborted || state == SdoState::kTimedOut) {
      if (state == SdoState::kTimedOut) {
        // Tell the server the transfer is over (CiA 301); it may never have seen the request.
        (void)link.transport.send(std::array{client.abort_frame(sdo_abort::kTimeout)});
      }
      rt::FaultText text;
      client.describe(text);
      throw SdoError(text.text, client.abort_code());
    }
    link.pump.wait_for_frames(link.transport, client.deadline_ns());
  }
}
}  // namespace

void sdo_download(SdoLink& link, SdoClient& client, std::uint16_t index, std::uint8_t subindex,
                  std::uint32_t value, std::uint8_t size_bytes) {
  run(link, client,
      client.start_download(index, subindex, value, size_bytes, link.pump.now_ns(),
                            link.timeout_ns));
}

std::uint32_t sdo_upload(SdoLink& link, SdoClient& client, std::uint16_t index,
                         std::uint8_t subindex) {
  run(link, client, client.start_upload(index, subindex, link.pump.now_ns(), link.timeout_ns));
  return client.value();
}

void sdo_download_all(SdoLink& link, SdoClient& client, const std::vector<SdoWrite>& writes) {
  for (const SdoWrite& write : writes) {
    try {
      sdo_download(link, client, write.index, write.subindex, write.value, write.size_bytes);
    } catch (const SdoError& error) {
      throw SdoError(std::string(error.what()) + " (setting " + write.what + ")",
                     error.abort_code());
    }
  }
}

}  // namespace moth::drivers::canopen
