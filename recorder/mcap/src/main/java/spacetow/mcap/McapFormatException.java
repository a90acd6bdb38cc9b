package spacetow.mcap;

import java.io.IOException;

/**
 * The one exception every reader of this package raises for a malformed file: bad magic, a record
 * that runs past its end or past the file, a CRC mismatch, an index that points at the wrong place,
 * a compressed chunk that does not decompress to its stated size. It carries where the problem is
 * ({@link #offset()}: the file offset of the record, or -1 when unknown), which record it was in
 * ({@link #recordType()}), and what was expected against what was found. Plain I/O failures of the
 * underlying stream are reported as ordinary {@link IOException}s, never as this type.
 */
public final class McapFormatException extends IOException {
    private static final long serialVersionUID = 1L;

    private final long offset;
    private final String recordType;
    private final String expected;
    private final String actual;

    /**
     * @param problem what is wrong, e.g. "truncated record" or "CRC mismatch"
     * @param offset file offset of the record concerned, or -1 when unknown
     * @param recordType record type name ("Chunk", "Footer", ...) or "file" for file-level problems
     */
    public McapFormatException(String problem, long offset, String recordType, String expected, String actual) {
        super(problem + " in " + recordType + (offset >= 0 ? " at offset " + offset : "")
                + ": expected " + expected + ", got " + actual);
        this.offset = offset;
        this.recordType = recordType;
        this.expected = expected;
        this.actual = actual;
    }

    /** File offset of the record concerned, or -1 when it is not known. */
    public long offset() {
        return offset;
    }

    /** The record type the problem was found in, or "file" for problems of the file as a whole. */
    public String recordType() {
        return recordType;
    }

    /** What a well-formed file has at that place. */
    public String expected() {
        return expected;
    }

    /** What this file has there. */
    public String actual() {
        return actual;
    }
}
