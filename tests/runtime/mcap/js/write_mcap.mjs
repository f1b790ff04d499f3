// Independent writer for the gnc_mcap tests: writes an MCAP file with @mcap/core's McapWriter
// (schemas and channels repeated inside chunks, channel ids from 0), for the C++ reader to read.
//   node write_mcap.mjs FILE none|lz4 CHANNELS MESSAGES
// Message i goes to channel i % CHANNELS with sequence i, log time 1e9 + 1000 i ns, publish time
// log time - 7 ns, and data bytes (i + k) % 251 for k < 16 + i % 50.
import { open } from "node:fs/promises";
import { McapWriter } from "@mcap/core";
import lz4 from "lz4js";

const [file, compression, channelsArg, messagesArg] = process.argv.slice(2);
const channels = Number(channelsArg);
const messages = Number(messagesArg);
const handle = await open(file, "w");
let position = 0n;
const writable = {
  write: async (buffer) => {
    await handle.write(buffer);
    position += BigInt(buffer.byteLength);
  },
  position: () => position,
};
const writer = new McapWriter({
  writable,
  chunkSize: 8 * 1024,
  compressChunk:
    compression === "lz4"
      ? (data) => ({ compression: "lz4", compressedData: lz4.compress(data) })
      : undefined,
});
await writer.start({ profile: "js-profile", library: "mcap-js" });
const schemaId = await writer.registerSchema({
  name: "js::Sample",
  encoding: "omgidl",
  data: new TextEncoder().encode("module js { struct Sample { octet b; }; };"),
});
const ids = [];
for (let c = 0; c < channels; c++)
  ids.push(await writer.registerChannel({
    topic: `/js${c}`, schemaId, messageEncoding: "cdr", metadata: new Map([["k", `v${c}`]]),
  }));
for (let i = 0; i < messages; i++) {
  const data = new Uint8Array(16 + (i % 50));
  for (let k = 0; k < data.length; k++) data[k] = (i + k) % 251;
  const logTime = 1000000000n + 1000n * BigInt(i);
  await writer.addMessage({
    channelId: ids[i % channels], sequence: i, logTime, publishTime: logTime - 7n, data,
  });
}
await writer.end();
await handle.close();
