package spacetow.mcap;

import java.util.Arrays;

/**
 * Where one channel's messages sit in the preceding chunk: parallel arrays of log times and
 * offsets into the chunk's uncompressed records, in the order they were written.
 */
public record MessageIndex(int channelId, long[] logTimes, long[] offsets) implements McapRecord {
    public MessageIndex {
        Fields.u16("channel id", channelId);
        if (logTimes.length != offsets.length) {
            throw new IllegalArgumentException("logTimes and offsets must have the same length but had "
                    + logTimes.length + " and " + offsets.length);
        }
    }

    /** Number of entries. */
    public int size() {
        return logTimes.length;
    }

    @Override
    public int opcode() {
        return Opcode.MESSAGE_INDEX;
    }

    @Override
    public boolean equals(Object other) {
        return other instanceof MessageIndex m && channelId == m.channelId && Arrays.equals(logTimes, m.logTimes)
                && Arrays.equals(offsets, m.offsets);
    }

    @Override
    public int hashCode() {
        return channelId * 31 + Arrays.hashCode(offsets);
    }

    @Override
    public String toString() {
        return "MessageIndex[channel=" + channelId + ", entries=" + logTimes.length + "]";
    }
}
