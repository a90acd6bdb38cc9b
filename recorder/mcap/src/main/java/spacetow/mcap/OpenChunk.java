package spacetow.mcap;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/** The chunk a writer is filling: its uncompressed records, time range and per-channel message index. */
final class OpenChunk {
    private final ByteSink records = new ByteSink(1 << 16);
    /** Message index entries by channel id (null: no message on it yet in any chunk). */
    private LongPairs[] indexes = new LongPairs[16];
    private long messages;
    private long startTime;
    private long endTime;

    int size() {
        return records.size();
    }

    byte[] records() {
        return records.array();
    }

    long startTime() {
        return startTime;
    }

    long endTime() {
        return endTime;
    }

    void add(McapRecord record) {
        if (record instanceof Message m) {
            addMessage(m.channelId(), m.sequence(), m.logTime(), m.publishTime(), m.data(), 0, m.data().length);
            return;
        }
        // Records inside chunks are never padded: the conformance pad variants pad only top-level records.
        RecordCodec.write(records, record, false, true);
    }

    /** A Message record from its fields ({@link RecordCodec#writeMessage}), indexed by its log time. */
    void addMessage(int channelId, long sequence, long logTime, long publishTime, byte[] data, int offset, int length) {
        if (messages == 0 || Long.compareUnsigned(logTime, startTime) < 0) {
            startTime = logTime;
        }
        if (messages == 0 || Long.compareUnsigned(logTime, endTime) > 0) {
            endTime = logTime;
        }
        messages++;
        index(channelId).add(logTime, records.size());
        RecordCodec.writeMessage(records, channelId, sequence, logTime, publishTime, data, offset, length);
    }

    /** The channel's index in this chunk, kept from chunk to chunk so that a steady stream allocates nothing. */
    private LongPairs index(int channelId) {
        if (channelId >= indexes.length) {
            indexes = Arrays.copyOf(indexes, Math.max(channelId + 1, 2 * indexes.length));
        }
        LongPairs pairs = indexes[channelId];
        if (pairs == null) {
            pairs = new LongPairs();
            indexes[channelId] = pairs;
        }
        return pairs;
    }

    /** One MessageIndex per channel with messages in this chunk, in channel-id order. */
    List<MessageIndex> messageIndexes() {
        List<MessageIndex> out = new ArrayList<>();
        for (int channel = 0; channel < indexes.length; channel++) {
            LongPairs pairs = indexes[channel];
            if (pairs != null && !pairs.isEmpty()) {
                out.add(new MessageIndex(channel, pairs.firsts(), pairs.seconds()));
            }
        }
        return out;
    }

    void reset() {
        records.reset();
        for (LongPairs pairs : indexes) {
            if (pairs != null) {
                pairs.clear();
            }
        }
        messages = 0;
        startTime = 0;
        endTime = 0;
    }

    /** A growable list of (long, long) pairs without boxing. */
    private static final class LongPairs {
        private long[] values = new long[32];
        private int size;

        void add(long first, long second) {
            if (size + 2 > values.length) {
                values = Arrays.copyOf(values, values.length * 2);
            }
            values[size++] = first;
            values[size++] = second;
        }

        boolean isEmpty() {
            return size == 0;
        }

        void clear() {
            size = 0;
        }

        long[] firsts() {
            long[] out = new long[size / 2];
            for (int i = 0; i < out.length; i++) {
                out[i] = values[2 * i];
            }
            return out;
        }

        long[] seconds() {
            long[] out = new long[size / 2];
            for (int i = 0; i < out.length; i++) {
                out[i] = values[2 * i + 1];
            }
            return out;
        }
    }
}
