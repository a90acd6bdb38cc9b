package spacetow.mcap;

import java.util.Arrays;

/** One message on a channel: sequence number (uint32), log and publish times (uint64 ns), payload. */
public record Message(int channelId, long sequence, long logTime, long publishTime, byte[] data) implements McapRecord {
    public Message {
        Fields.u16("channel id", channelId);
        Fields.u32("sequence", sequence);
        Fields.bytes("data", data);
    }

    @Override
    public int opcode() {
        return Opcode.MESSAGE;
    }

    @Override
    public boolean equals(Object other) {
        return other instanceof Message m && channelId == m.channelId && sequence == m.sequence
                && logTime == m.logTime && publishTime == m.publishTime && Arrays.equals(data, m.data);
    }

    @Override
    public int hashCode() {
        return (int) ((channelId * 31L + logTime) * 31 + Arrays.hashCode(data));
    }

    @Override
    public String toString() {
        return "Message[channel=" + channelId + ", sequence=" + sequence + ", logTime=" + Long.toUnsignedString(logTime)
                + ", publishTime=" + Long.toUnsignedString(publishTime) + ", data=" + data.length + " bytes]";
    }
}
