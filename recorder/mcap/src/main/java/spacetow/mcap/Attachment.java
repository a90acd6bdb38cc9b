package spacetow.mcap;

import java.util.Arrays;

/**
 * A file attached to the recording. {@code crc} is the CRC32 of the record's fields before it
 * (0: not computed); the writer computes it itself, so writers pass 0.
 */
public record Attachment(long logTime, long createTime, String name, String mediaType, byte[] data, long crc)
        implements McapRecord {
    public Attachment {
        Fields.text("name", name);
        Fields.text("mediaType", mediaType);
        Fields.bytes("data", data);
        Fields.u32("crc", crc);
    }

    /** An attachment whose CRC the writer fills in. */
    public Attachment(long logTime, long createTime, String name, String mediaType, byte[] data) {
        this(logTime, createTime, name, mediaType, data, 0);
    }

    @Override
    public int opcode() {
        return Opcode.ATTACHMENT;
    }

    @Override
    public boolean equals(Object other) {
        return other instanceof Attachment a && logTime == a.logTime && createTime == a.createTime
                && name.equals(a.name) && mediaType.equals(a.mediaType) && Arrays.equals(data, a.data) && crc == a.crc;
    }

    @Override
    public int hashCode() {
        return name.hashCode() * 31 + Arrays.hashCode(data);
    }

    @Override
    public String toString() {
        return "Attachment[name=" + name + ", mediaType=" + mediaType + ", data=" + data.length + " bytes]";
    }
}
