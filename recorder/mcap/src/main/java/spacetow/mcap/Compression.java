package spacetow.mcap;

/** Chunk compression, with the name the format stores in Chunk and ChunkIndex records. */
public enum Compression {
    /** Records stored as they are. */
    NONE(""),
    /** LZ4 frame format (not raw LZ4 blocks), as the official libraries write it. */
    LZ4("lz4"),
    /** Zstandard frames. */
    ZSTD("zstd");

    private final String wireName;

    Compression(String wireName) {
        this.wireName = wireName;
    }

    /** The name stored in the file: "", "lz4" or "zstd". */
    public String wireName() {
        return wireName;
    }

    /** The compression with that stored name, or null when this library does not support it. */
    public static Compression fromWireName(String name) {
        for (Compression c : values()) {
            if (c.wireName.equals(name)) {
                return c;
            }
        }
        return null;
    }
}
