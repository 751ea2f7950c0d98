// Bounded<GeneratedPubSubType>: the generated TopicDataType of a type whose
// every sequence and string is bounded, marked as bounded so Fast DDS may
// deliver it by data sharing (DESIGN section 7).
//
// fastddsgen 2.3 reports any type holding a sequence as unbounded, even a
// sequence<T, N>; Fast DDS 2.9 then refuses data-sharing delivery for it and
// every sample goes through the shared-memory transport with its protocol
// traffic (heartbeats, acknowledgements) and extra thread wake-ups. For a
// type whose sequences and strings all carry a bound, the generated
// getMaxCdrSerializedSize() (the TopicDataType's m_typeSize, the size of a
// data-sharing pool slot) is a true upper bound, so the claim is sound.
//
// REQUIRES: GeneratedPubSubType's IDL type has only bounded sequences and
//           strings (check the IDL when using it; idl/sensor.idl and
//           idl/world.idl say so at the type). Both ends of a topic must use
//           the same wrapper, or the reader falls back to the transport.
// PROVIDES: the generated type with is_bounded() true; nothing else changes
//           (same type name, same serialisation).
#pragma once

namespace legged::dds {

template <typename GeneratedPubSubType>
class Bounded : public GeneratedPubSubType {
 public:
  bool is_bounded() const override { return true; }
};

}  // namespace legged::dds
