package spacetow.mcap;

import java.io.BufferedInputStream;
import java.io.ByteArrayInputStream;
import java.io.Closeable;
import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.HexFormat;
import java.util.zip.CRC32;

/**
 * Reads an MCAP file front to back from any {@link InputStream}: {@link #next()} returns every
 * record in file order (with {@link ReadOptions#expandChunks()}, the Schema, Channel and Message
 * records inside each chunk take the Chunk's place), then {@code null} after the closing magic.
 *
 * <p>Checks: both magics, Header first, every record's length against the bytes that really
 * follow (a record body is read in growing pieces, so a huge length on a short file fails after
 * reading what is there, not after allocating what it claims), every non-zero CRC, and that the
 * file does not end before its Footer, that no schema or channel id is redefined differently
 * ({@link Definitions}), and that no chunk or record passes the limits of {@link ReadOptions}. Bytes after a record's known fields are skipped. Records
 * with opcodes the specification does not define are skipped. Every malformation is a
 * {@link McapFormatException}.
 *
 * <p>The stream is read through a 64 KiB buffer (unless it is already buffered or in memory), so
 * the reader may consume bytes past the closing magic. {@link #close()} closes the underlying stream.
 */
public final class McapStreamReader implements Closeable {
    /** Records longer than this cannot be held in one Java array. */
    static final long MAX_RECORD = Integer.MAX_VALUE - 8;
    private static final int FIRST_PIECE = 1 << 20;

    private final InputStream in;
    private final ReadOptions options;
    private final CRC32 dataCrc = new CRC32();
    private final CRC32 summaryCrc = new CRC32();
    private final ArrayDeque<McapRecord> chunkRecords = new ArrayDeque<>();
    private final Definitions definitions = new Definitions();
    private long position;
    private long recordOffset = -1;
    private boolean started;
    private boolean headerSeen;
    private boolean dataEnded;
    private long dataEndEnd = -1;
    private boolean done;

    public McapStreamReader(InputStream in) {
        this(in, ReadOptions.defaults());
    }

    public McapStreamReader(InputStream in, ReadOptions options) {
        this.in = in instanceof BufferedInputStream || in instanceof ByteArrayInputStream ? in
                : new BufferedInputStream(in, 1 << 16);
        this.options = options;
    }

    /** File offset of the record last returned (for records from a chunk: the Chunk's offset). */
    public long recordOffset() {
        return recordOffset;
    }

    /** Bytes consumed from the stream so far. */
    public long position() {
        return position;
    }

    /** The next record, or {@code null} once the closing magic has been read. */
    public McapRecord next() throws IOException {
        if (!chunkRecords.isEmpty()) {
            return chunkRecords.poll();
        }
        if (done) {
            return null;
        }
        if (!started) {
            readMagic("opening magic");
            started = true;
        }
        while (true) {
            McapRecord record = readRecord();
            if (record == null) {
                continue;
            }
            if (record instanceof Footer) {
                readMagic("closing magic");
                done = true;
                return record;
            }
            if (record instanceof Chunk chunk && options.expandChunks()) {
                byte[] records = ChunkCodec.decompress(chunk, recordOffset, options.validateCrcs(),
                        options.maxChunkBytes());
                for (ChunkContents.Entry entry : ChunkContents.parse(records, recordOffset, options.validateCrcs())) {
                    definitions.learn(entry.record(), recordOffset);
                    chunkRecords.add(entry.record());
                }
                if (chunkRecords.isEmpty()) {
                    continue;
                }
                return chunkRecords.poll();
            }
            definitions.learn(record, recordOffset);
            return record;
        }
    }

    @Override
    public void close() throws IOException {
        in.close();
    }

    /** Reads one top-level record; returns null for a skipped (unknown) record. */
    private McapRecord readRecord() throws IOException {
        recordOffset = position;
        byte[] prefix = readExactly(RecordCodec.RECORD_PREFIX, "record", "a record (the file ends without a Footer)");
        int opcode = prefix[0] & 0xFF;
        long length = littleEndian(prefix, 1);
        String type = Opcode.name(opcode);
        if (!headerSeen && opcode != Opcode.HEADER) {
            throw new McapFormatException("first record is not a Header", recordOffset, type, "Header", type);
        }
        if (Long.compareUnsigned(length, options.maxRecordBytes()) > 0) {
            // Past the limit the body is skipped, not held: a short file is still reported as cut short.
            skipExactly(length, type, Long.toUnsignedString(length) + " bytes of record body");
            SeekableSource.checkRecordLength(recordOffset, opcode, length, options);
        }
        byte[] body = readExactly((int) length, type, length + " bytes of record body");
        trackCrcs(opcode, prefix, body);
        if (!Opcode.isKnown(opcode)) {
            return null;
        }
        headerSeen = true;
        McapRecord record = RecordCodec.decode(opcode, new ByteSource(body, 0, body.length, recordOffset, type),
                options.validateCrcs());
        checkSectionCrc(record);
        return record;
    }

    private void trackCrcs(int opcode, byte[] prefix, byte[] body) {
        if (!options.validateCrcs()) {
            return;
        }
        if (!dataEnded && opcode != Opcode.DATA_END) {
            dataCrc.update(prefix);
            dataCrc.update(body);
        } else if (dataEnded && opcode != Opcode.FOOTER) {
            summaryCrc.update(prefix);
            summaryCrc.update(body);
        } else if (opcode == Opcode.FOOTER) {
            summaryCrc.update(prefix);
            summaryCrc.update(body, 0, Math.min(16, body.length));
        }
    }

    private void checkSectionCrc(McapRecord record) throws McapFormatException {
        if (record instanceof DataEnd end) {
            dataEnded = true;
            dataEndEnd = position;
            if (options.validateCrcs() && end.dataSectionCrc() != 0 && end.dataSectionCrc() != dataCrc.getValue()) {
                throw new McapFormatException("CRC mismatch", recordOffset, "DataEnd",
                        "data_section_crc " + end.dataSectionCrc(), "crc " + dataCrc.getValue() + " of the data section");
            }
        } else if (record instanceof Footer footer && options.validateCrcs() && dataEnded && footer.summaryCrc() != 0
                && (footer.summaryStart() == 0 || footer.summaryStart() == dataEndEnd)) {
            if (footer.summaryCrc() != summaryCrc.getValue()) {
                throw new McapFormatException("CRC mismatch", recordOffset, "Footer", "summary_crc " + footer.summaryCrc(),
                        "crc " + summaryCrc.getValue() + " of the summary section");
            }
        }
    }

    private void readMagic(String what) throws IOException {
        long at = position;
        byte[] magic = readExactly(McapWriter.MAGIC.length, "file", "the " + what);
        if (!Arrays.equals(magic, McapWriter.MAGIC)) {
            throw new McapFormatException("bad " + what + " at offset " + at, at, "file",
                    HexFormat.of().formatHex(McapWriter.MAGIC), HexFormat.of().formatHex(magic));
        }
        if (options.validateCrcs() && !started) {
            dataCrc.update(magic);
        }
    }

    /**
     * Reads exactly {@code length} bytes. The buffer starts at no more than 1 MiB and doubles as
     * bytes arrive, so a corrupt length costs memory in proportion to the data actually present.
     */
    private byte[] readExactly(int length, String type, String expected) throws IOException {
        byte[] buffer = new byte[Math.min(length, FIRST_PIECE)];
        int filled = 0;
        while (filled < length) {
            if (filled == buffer.length) {
                buffer = Arrays.copyOf(buffer, (int) Math.min(length, 2L * buffer.length));
            }
            int n = in.read(buffer, filled, buffer.length - filled);
            if (n < 0) {
                position += filled;
                throw new McapFormatException("truncated file", recordOffset < 0 ? 0 : recordOffset, type, expected,
                        "end of file after " + filled + " bytes at offset " + position);
            }
            filled += n;
        }
        position += length;
        return buffer;
    }

    /** Skips {@code length} bytes (unsigned) without holding them; a stream that ends first is a truncated file. */
    private void skipExactly(long length, String type, String expected) throws IOException {
        long skipped = 0;
        byte[] piece = new byte[1 << 16];
        while (Long.compareUnsigned(skipped, length) < 0) {
            long left = length - skipped;
            int n = in.read(piece, 0, Long.compareUnsigned(left, piece.length) < 0 ? (int) left : piece.length);
            if (n < 0) {
                position += skipped;
                throw new McapFormatException("truncated file", recordOffset, type, expected,
                        "end of file after " + skipped + " bytes at offset " + position);
            }
            skipped += n;
        }
        position += length;
    }

    static long littleEndian(byte[] bytes, int offset) {
        long value = 0;
        for (int i = 7; i >= 0; i--) {
            value = value << 8 | (bytes[offset + i] & 0xFF);
        }
        return value;
    }
}
