package spacetow.mcap;

/** Record opcodes of the MCAP format, and their names as the specification spells them. */
public final class Opcode {
    public static final int HEADER = 0x01;
    public static final int FOOTER = 0x02;
    public static final int SCHEMA = 0x03;
    public static final int CHANNEL = 0x04;
    public static final int MESSAGE = 0x05;
    public static final int CHUNK = 0x06;
    public static final int MESSAGE_INDEX = 0x07;
    public static final int CHUNK_INDEX = 0x08;
    public static final int ATTACHMENT = 0x09;
    public static final int ATTACHMENT_INDEX = 0x0A;
    public static final int STATISTICS = 0x0B;
    public static final int METADATA = 0x0C;
    public static final int METADATA_INDEX = 0x0D;
    public static final int SUMMARY_OFFSET = 0x0E;
    public static final int DATA_END = 0x0F;

    private static final String[] NAMES = {
        "Reserved", "Header", "Footer", "Schema", "Channel", "Message", "Chunk", "MessageIndex",
        "ChunkIndex", "Attachment", "AttachmentIndex", "Statistics", "Metadata", "MetadataIndex",
        "SummaryOffset", "DataEnd"
    };

    private Opcode() {
    }

    /** Whether the specification defines this opcode (0x01 to 0x0F). */
    public static boolean isKnown(int opcode) {
        return opcode >= HEADER && opcode <= DATA_END;
    }

    /** The record type name, e.g. "ChunkIndex", or "opcode 0x80" for an unknown opcode. */
    public static String name(int opcode) {
        return isKnown(opcode) ? NAMES[opcode] : String.format("opcode 0x%02x", opcode);
    }
}
