package spacetow.mcap;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/** The chunk a writer is filling: its uncompressed records, time range and per-channel message index. */
final class OpenChunk {
    private final ByteSink records = new ByteSink(1 << 16);
    private final Map<Integer, LongPairs> indexes = new TreeMap<>();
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
        if (record instanceof Message message) {
            long time = message.logTime();
            if (messages == 0 || Long.compareUnsigned(time, startTime) < 0) {
                startTime = time;
            }
            if (messages == 0 || Long.compareUnsigned(time, endTime) > 0) {
                endTime = time;
            }
            messages++;
            indexes.computeIfAbsent(message.channelId(), id -> new LongPairs()).add(time, records.size());
        }
        // Records inside chunks are never padded: the conformance pad variants pad only top-level records.
        RecordCodec.write(records, record, false, true);
    }

    /** One MessageIndex per channel with messages in this chunk, in channel-id order. */
    List<MessageIndex> messageIndexes() {
        List<MessageIndex> out = new ArrayList<>(indexes.size());
        indexes.forEach((channel, pairs) -> out.add(new MessageIndex(channel, pairs.firsts(), pairs.seconds())));
        return out;
    }

    void reset() {
        records.reset();
        indexes.clear();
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
                values = java.util.Arrays.copyOf(values, values.length * 2);
            }
            values[size++] = first;
            values[size++] = second;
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
