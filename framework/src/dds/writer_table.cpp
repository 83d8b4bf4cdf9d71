#include "writer_table.hpp"

namespace imanav::dds {

WriterTable::Result WriterTable::accept(std::uint64_t writer_id, dds_instance_handle_t publication,
                                        dds_instance_handle_t instance, std::uint64_t seq) {
  WriterRecord* r = nullptr;
  for (auto& rec : records_) {
    if (rec.writer_id == writer_id) r = &rec;
  }
  if (!r || r->publication != publication) {
    if (!r) r = &records_.emplace_back();
    *r = WriterRecord{writer_id, publication, instance, seq + 1, kNoWatermark, false, false, false};
    return {Verdict::InOrder, 0, r};
  }
  r->instance = instance;
  if (seq < r->next_seq) return {Verdict::Stale, 0, r};
  const std::uint64_t missing = seq - r->next_seq;
  r->next_seq = seq + 1;
  return {missing ? Verdict::Gap : Verdict::InOrder, missing, r};
}

WriterRecord* WriterTable::byInstance(dds_instance_handle_t instance) {
  for (auto& rec : records_) {
    if (rec.instance == instance) return &rec;
  }
  return nullptr;
}

WriterRecord* WriterTable::byPublication(dds_instance_handle_t publication) {
  for (auto& rec : records_) {
    if (rec.publication == publication) return &rec;
  }
  return nullptr;
}

}  // namespace imanav::dds
