#pragma once
// imanav over Cyclone DDS: the transport that carries imanav::Message
// streams between processes (docs/distributed.md). Middleware only: nothing
// here knows about graphs, nodes or executors.
//
// How an executor is meant to use it, for a graph split over processes:
//
//  * One Domain per process (Domain(Domain::idFromEnvironment(0))), created
//    from configs/dds/loopback.xml unless a config file is given. Destroy
//    every writer and reader before it.
//  * One StreamWriter per node output port (per channel, for array outputs)
//    that feeds a node in another process, on topicName(graph, node, port)
//    and named uniquely and repeatably (writerIdFromName(name) is its id on
//    the wire), e.g. "<process>/<node>/<port>".
//      - every emitted message: write(message);
//      - whenever the threaded executor computes the port's watermark w
//        ("messages that follow have t > w"): watermark(w);
//      - when the node finishes (or the process stops cleanly): close(),
//        which sends END.
//  * One StreamReader per input connection that crosses a process, on the
//    producer's topic, with the connection's QosSpec (parseQos() of its
//    `qos` YAML; QosSpec::replay() by default). Its events drive the
//    connection's channel:
//      - Data: deliver event.message (per writer in the writer's order);
//      - Watermark: advance the channel's watermark to event.watermark;
//      - End: the channel ended (once every writer of the topic ended);
//      - Gap: count and report event.missing lost samples (realtime QoS);
//        in replay, a gap is a fault;
//      - PublisherLost: the producer died without END: end the channel as
//        degraded, or wait for it to come back (a restarted writer with the
//        same name is a new incarnation);
//      - QosIncompatible: a configuration error, event.text says which
//        policy on which topic;
//      - DeadlineMissed, Malformed: report.
//    Wait with next(event, timeout); interrupt() wakes it for shutdown.
//
// Writers and readers of one topic must agree on the message type and on
// compatible QoS (qos.hpp). Writer and reader calls do not allocate in the
// steady state.
#include "imanav/dds/dds_error.hpp"
#include "imanav/dds/domain.hpp"
#include "imanav/dds/qos.hpp"
#include "imanav/dds/stream_envelope.hpp"
#include "imanav/dds/stream_event.hpp"
#include "imanav/dds/stream_reader.hpp"
#include "imanav/dds/stream_writer.hpp"
#include "imanav/dds/topic_name.hpp"
#include "imanav/dds/writer_id.hpp"
