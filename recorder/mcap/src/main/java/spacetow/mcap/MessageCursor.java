package spacetow.mcap;

import java.io.IOException;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.PriorityQueue;
import java.util.Set;
import java.util.TreeSet;

/**
 * Messages of an indexed file matching a {@link MessageQuery}, in log-time order; ties keep file
 * order (chunk start offset, then offset inside the chunk), so the order is deterministic.
 *
 * <p>Chunks are loaded lazily in order of their first log time: a message is returned only once
 * every chunk that could hold an earlier one has been loaded, so overlapping chunks still come
 * out merged. Inside a chunk with message indexes only the wanted channels' entries in the time
 * range are decoded; each entry is checked to point at a Message of that channel and log time.
 */
public final class MessageCursor {
    /** Log time (unsigned), then file order: deterministic because no two pending messages share both. */
    private static final Comparator<Pending> ORDER = (a, b) -> {
        int byTime = Long.compareUnsigned(a.logTime(), b.logTime());
        if (byTime != 0) {
            return byTime;
        }
        int byChunk = Long.compare(a.fileOrder(), b.fileOrder());
        return byChunk != 0 ? byChunk : Long.compare(a.offsetInChunk(), b.offsetInChunk());
    };

    private final McapIndexedReader reader;
    private final MessageQuery query;
    private final Set<Integer> wantedChannels = new TreeSet<>();
    private final List<ChunkIndex> chunks = new ArrayList<>();
    private final PriorityQueue<Pending> pending = new PriorityQueue<>(ORDER);
    private int nextChunk;

    MessageCursor(McapIndexedReader reader, MessageQuery query) {
        this.reader = reader;
        this.query = query;
        Summary summary = reader.summary();
        summary.channels().forEach((id, channel) -> {
            if (query.wantsTopic(channel.topic())) {
                wantedChannels.add(id);
            }
        });
        for (ChunkIndex chunk : summary.chunkIndexes()) {
            if (query.overlaps(chunk.messageStartTime(), chunk.messageEndTime()) && mayHoldWantedChannel(chunk)) {
                chunks.add(chunk);
            }
        }
        chunks.sort(Comparator.comparing(ChunkIndex::messageStartTime, Long::compareUnsigned)
                .thenComparingLong(ChunkIndex::chunkStartOffset));
        for (McapIndexedReader.IndexedMessage loose : reader.looseMessages()) {
            if (wantedChannels.contains(loose.channelId()) && query.containsTime(loose.logTime())) {
                pending.add(new Pending(loose.logTime(), null, -1, loose.offset()));
            }
        }
    }

    /** The next matching message, or {@code null} when there are no more. */
    public MessageView next() throws IOException {
        while (nextChunk < chunks.size() && (pending.isEmpty()
                || Long.compareUnsigned(chunks.get(nextChunk).messageStartTime(), pending.peek().logTime()) <= 0)) {
            load(chunks.get(nextChunk++));
        }
        Pending next = pending.poll();
        if (next == null) {
            return null;
        }
        Message message = next.message() != null ? next.message() : readLoose(next.offsetInChunk());
        Summary summary = reader.summary();
        Channel channel = summary.channels().get(message.channelId());
        Schema schema = channel.schemaId() == 0 ? null : summary.schemas().get(channel.schemaId());
        return new MessageView(schema, channel, message);
    }

    /** A message outside chunks, read again from where the opening scan found it. */
    private Message readLoose(long offset) throws IOException {
        return (Message) reader.source().readRecord(offset, Opcode.MESSAGE, "message found by the scan").record();
    }

    /** With message indexes present, a chunk none of whose indexed channels is wanted can be skipped. */
    private boolean mayHoldWantedChannel(ChunkIndex chunk) {
        if (chunk.messageIndexOffsets().isEmpty()) {
            return true;
        }
        for (Integer channel : chunk.messageIndexOffsets().keySet()) {
            if (wantedChannels.contains(channel)) {
                return true;
            }
        }
        return false;
    }

    private void load(ChunkIndex index) throws IOException {
        reader.countChunkRead();
        SeekableSource source = reader.source();
        SeekableSource.Located located = source.readRecord(index.chunkStartOffset(), Opcode.CHUNK, "ChunkIndex offset");
        McapIndexedReader.checkLength(located, index.chunkLength(), "ChunkIndex");
        byte[] records = ChunkCodec.decompress((Chunk) located.record(), located.offset(), true,
                source.maxChunkBytes());
        if (index.messageIndexOffsets().isEmpty()) {
            for (ChunkContents.Entry entry : ChunkContents.parse(records, located.offset(), true)) {
                reader.definitions().learn(entry.record(), located.offset());
                if (entry.record() instanceof Message message && wantedChannels.contains(message.channelId())
                        && query.containsTime(message.logTime())) {
                    pending.add(new Pending(message.logTime(), message, located.offset(), entry.offsetInChunk()));
                }
            }
            return;
        }
        for (McapRecord definition : ChunkContents.definitions(records, located.offset())) {
            reader.definitions().learn(definition, located.offset());
        }
        for (Map.Entry<Integer, Long> entry : index.messageIndexOffsets().entrySet()) {
            if (wantedChannels.contains(entry.getKey())) {
                loadIndexed(records, located.offset(), entry.getKey(), entry.getValue());
            }
        }
    }

    private void loadIndexed(byte[] records, long chunkOffset, int channelId, long indexOffset) throws IOException {
        SeekableSource.Located located = reader.source().readRecord(indexOffset, Opcode.MESSAGE_INDEX,
                "ChunkIndex message_index_offsets");
        MessageIndex index = (MessageIndex) located.record();
        if (index.channelId() != channelId) {
            throw new McapFormatException("message index for the wrong channel", indexOffset, "MessageIndex",
                    "channel " + channelId, "channel " + index.channelId());
        }
        for (int i = 0; i < index.size(); i++) {
            if (!query.containsTime(index.logTimes()[i])) {
                continue;
            }
            Message message = messageAt(records, chunkOffset, index.offsets()[i], indexOffset);
            if (message.channelId() != channelId || message.logTime() != index.logTimes()[i]) {
                throw new McapFormatException("message index entry disagrees with the message", indexOffset,
                        "MessageIndex", "channel " + channelId + " at log time " + Long.toUnsignedString(index.logTimes()[i]),
                        "channel " + message.channelId() + " at log time " + Long.toUnsignedString(message.logTime()));
            }
            pending.add(new Pending(message.logTime(), message, chunkOffset, index.offsets()[i]));
        }
    }

    /** Decodes the Message record at {@code offset} inside a chunk's records. */
    static Message messageAt(byte[] records, long chunkOffset, long offset, long indexOffset) throws McapFormatException {
        if (offset < 0 || offset > records.length - RecordCodec.RECORD_PREFIX) {
            throw new McapFormatException("message index offset outside the chunk", indexOffset, "MessageIndex",
                    "an offset below " + (records.length - RecordCodec.RECORD_PREFIX + 1), Long.toUnsignedString(offset));
        }
        ByteSource prefix = new ByteSource(records, (int) offset, records.length, chunkOffset, "Chunk");
        int opcode = prefix.u8("opcode");
        long length = prefix.u64("length");
        if (opcode != Opcode.MESSAGE || Long.compareUnsigned(length, prefix.remaining()) > 0) {
            throw new McapFormatException("message index entry does not point at a Message", indexOffset, "MessageIndex",
                    "a Message record at chunk offset " + offset,
                    Opcode.name(opcode) + " of length " + Long.toUnsignedString(length));
        }
        int body = prefix.position();
        return (Message) RecordCodec.decode(Opcode.MESSAGE,
                new ByteSource(records, body, body + (int) length, chunkOffset, "Message at chunk offset " + offset), true);
    }

    /**
     * A message waiting to be returned. For messages in chunks: decoded, fileOrder is the chunk's
     * offset. For messages outside chunks: not yet read (message null), fileOrder -1 and
     * offsetInChunk their file offset.
     */
    private record Pending(long logTime, Message message, long fileOrder, long offsetInChunk) {
    }
}
