#include "imanav/dds/stream_envelope.hpp"

namespace imanav::dds {

std::string_view streamKindName(StreamKind k) {
  switch (k) {
    case StreamKind::Data: return "data";
    case StreamKind::Watermark: return "watermark";
    case StreamKind::End: return "end";
  }
  return "?";
}

}  // namespace imanav::dds
