// Independent reader for the gnc_mcap tests: reads an MCAP file with @mcap/core (indexed reader
// through the summary, and stream reader record by record), both with CRC validation, and
// checks the data section CRC itself. Prints a JSON summary; exits 1 with the error otherwise.
//   node read_mcap.mjs FILE
import { open } from "node:fs/promises";
import { readFileSync } from "node:fs";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { crc32 } from "@foxglove/crc";
import lz4 from "lz4js";
import { decompress as zstdDecompress } from "fzstd";

const decompressHandlers = {
  lz4: (data, size) => lz4.decompress(data, Number(size)),
  zstd: (data, size) => {
    const out = zstdDecompress(data);
    if (BigInt(out.byteLength) !== size) throw new Error(`zstd gave ${out.byteLength}, expected ${size}`);
    return out;
  },
};

function tally(map, topic) {
  map[topic] = (map[topic] ?? 0) + 1;
}

async function readIndexed(path) {
  const handle = await open(path, "r");
  try {
    const readable = {
      size: async () => BigInt((await handle.stat()).size),
      read: async (offset, length) => {
        const buf = new Uint8Array(Number(length));
        const { bytesRead } = await handle.read(buf, 0, Number(length), Number(offset));
        if (bytesRead !== Number(length)) throw new Error(`short read at ${offset}`);
        return buf;
      },
    };
    const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
    const counts = {};
    const sequences = {};
    let messages = 0;
    let lastLogTime = -1n;
    let ordered = true;
    for await (const m of reader.readMessages({ validateCrcs: true })) {
      const topic = reader.channelsById.get(m.channelId).topic;
      tally(counts, topic);
      if (m.logTime < lastLogTime) ordered = false;
      lastLogTime = m.logTime;
      (sequences[topic] ??= []).push(m.sequence);
      messages++;
    }
    const channels = {};
    for (const ch of reader.channelsById.values()) {
      const schema = reader.schemasById.get(ch.schemaId);
      channels[ch.topic] = {
        messageEncoding: ch.messageEncoding,
        schemaName: schema?.name ?? null,
        schemaEncoding: schema?.encoding ?? null,
        metadata: Object.fromEntries(ch.metadata),
      };
    }
    for (const topic of Object.keys(sequences)) sequences[topic].sort((a, b) => a - b);
    const metadata = [];
    for await (const m of reader.readMetadata()) metadata.push({ name: m.name, metadata: Object.fromEntries(m.metadata) });
    const stats = reader.statistics;
    return {
      profile: reader.header.profile,
      library: reader.header.library,
      messages,
      counts,
      ordered,
      sequences,
      channels,
      metadata,
      chunks: reader.chunkIndexes.length,
      compressions: [...new Set(reader.chunkIndexes.map((c) => c.compression))],
      statistics: {
        messageCount: Number(stats.messageCount),
        chunkCount: stats.chunkCount,
        channelCount: stats.channelCount,
        metadataCount: stats.metadataCount,
        messageStartTime: stats.messageStartTime.toString(),
        messageEndTime: stats.messageEndTime.toString(),
      },
      summaryOffsets: [...reader.summaryOffsetsByOpcode.keys()].sort((a, b) => a - b),
      summaryStart: Number(reader.footer.summaryStart),
    };
  } finally {
    await handle.close();
  }
}

function readStream(bytes) {
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  reader.append(bytes);
  const counts = {};
  let messages = 0;
  let dataSectionCrc;
  let footer = false;
  const metadata = [];
  const topics = new Map();
  for (let rec; (rec = reader.nextRecord()); ) {
    if (rec.type === "Channel") topics.set(rec.id, rec.topic);
    if (rec.type === "Message") {
      tally(counts, topics.get(rec.channelId));
      messages++;
    }
    if (rec.type === "Metadata") metadata.push({ name: rec.name, metadata: Object.fromEntries(rec.metadata) });
    if (rec.type === "DataEnd") dataSectionCrc = rec.dataSectionCrc;
    if (rec.type === "Footer") footer = true;
  }
  if (!reader.done()) throw new Error("stream reader: file ends before the closing magic");
  if (!footer) throw new Error("stream reader: no footer");
  return { messages, counts, metadata, dataSectionCrc };
}

try {
  const path = process.argv[2];
  const indexed = await readIndexed(path);
  const bytes = new Uint8Array(readFileSync(path));
  const stream = readStream(bytes);
  // The data section CRC covers every byte before the data end record (13 bytes before the
  // summary).
  const dataEnd = indexed.summaryStart - 13;
  const computed = crc32(bytes.subarray(0, dataEnd));
  if (stream.dataSectionCrc !== 0 && computed !== stream.dataSectionCrc)
    throw new Error(`data section CRC ${computed} != stored ${stream.dataSectionCrc}`);
  console.log(JSON.stringify({ indexed, stream: { messages: stream.messages, counts: stream.counts, metadata: stream.metadata }, dataSectionCrcValid: true }));
} catch (e) {
  console.error(`read_mcap: ${e.message}`);
  process.exit(1);
}
