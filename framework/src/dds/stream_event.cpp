#include "imanav/dds/stream_event.hpp"

namespace imanav::dds {

std::string_view eventKindName(StreamEvent::Kind k) {
  using K = StreamEvent::Kind;
  switch (k) {
    case K::Data: return "data";
    case K::Watermark: return "watermark";
    case K::End: return "end";
    case K::Gap: return "gap";
    case K::PublisherLost: return "publisher lost";
    case K::QosIncompatible: return "qos incompatible";
    case K::DeadlineMissed: return "deadline missed";
    case K::Malformed: return "malformed";
    case K::Refused: return "refused";
  }
  return "?";
}

}  // namespace imanav::dds
