#pragma once
// A board's parameter messages answered from its store (rigfw/param_store.hpp), for the board's
// LinkHandler (rigfw/link_endpoint.hpp) to call with what it admits:
//   param_list i  ->  param_info of parameter i (its name, type and the store's count)
//   param_get i   ->  param_value of parameter i
//   param_set     ->  the value, in RAM: ACK, or NACK unknown_parameter, read_only, out_of_range
//                     (detail: the index's low byte)
//   param_save    ->  the values to flash (the page without the newest copy): ACK, or NACK
//                     flash_failed (detail: righal::FlashResult)
// A repeat of a set or a save is answered without doing it again. When the values may change (the
// board's state allows it) is the board's to decide before it calls.
#include <stddef.h>
#include <stdint.h>

#include "rigfw/link_endpoint.hpp"
#include "rigfw/param_messages.hpp"
#include "rigfw/param_store.hpp"

namespace rigfw {

//! True for the ids answer_param() takes.
constexpr bool is_param_message(MessageId id) {
  return id == MessageId::param_list || id == MessageId::param_get || id == MessageId::param_set || id == MessageId::param_save;
}

template <size_t N>
LinkAnswer answer_param(ParamStore<N>& store, righal::Flash& flash, MessageId id, const uint8_t* payload, bool repeat,
                        uint8_t* reply) {
  LinkAnswer a;
  const auto refuse = [&a](Fault f, uint8_t detail) {
    a.fault = f;
    a.detail = detail;
    return a;
  };
  switch (id) {
    case MessageId::param_list:
    case MessageId::param_get: {
      const uint16_t index = detail::get_u16(payload);
      float value = 0;
      if (!store.get(index, value)) return refuse(Fault::unknown_parameter, static_cast<uint8_t>(index));
      const ParamSpec& spec = store.layout().params[index];
      const uint8_t type = param_type_f32 | (spec.access == ParamAccess::read_only ? param_type_read_only : 0);
      if (id == MessageId::param_list) {
        a.reply_id = MessageId::param_info;
        a.reply_len = static_cast<uint8_t>(put_param_info(reply, index, static_cast<uint16_t>(N), type, spec.name));
      } else {
        a.reply_id = MessageId::param_value;
        a.reply_len = static_cast<uint8_t>(put_param_value(reply, index, type, value));
      }
      return a;
    }
    case MessageId::param_set: {
      if (repeat) return a;
      uint16_t index = 0;
      float value = 0;
      get_param_set(payload, index, value);
      const Fault f = store.set(index, value);
      return f == Fault::none ? a : refuse(f, static_cast<uint8_t>(index));
    }
    case MessageId::param_save: {
      if (repeat) return a;
      const righal::FlashResult r = store.save(flash);
      return r == righal::FlashResult::ok ? a : refuse(Fault::flash_failed, static_cast<uint8_t>(r));
    }
    default: return refuse(Fault::not_supported, 0);
  }
}

} // namespace rigfw
