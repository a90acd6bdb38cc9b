package spacetow.mcap;

import com.github.luben.zstd.Zstd;
import com.github.luben.zstd.ZstdCompressCtx;
import com.github.luben.zstd.ZstdDecompressCtx;
import com.github.luben.zstd.ZstdInputStream;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.Arrays;
import java.util.zip.CRC32;
import net.jpountz.lz4.LZ4Factory;
import net.jpountz.lz4.LZ4FrameOutputStream;
import net.jpountz.xxhash.XXHashFactory;

/**
 * Compresses chunk records for the writer and expands them for the readers. A stated size above
 * the reader's chunk limit ({@link ReadOptions#maxChunkBytes()}) is refused before anything is
 * allocated. Below it, expansion trusts the stated size for allocation only up to
 * {@link #DIRECT_LIMIT} and 64 times the compressed size: beyond that chunks are decompressed as a
 * stream into a buffer that grows with the bytes actually produced, and every decoder stops one
 * byte past the stated size, so neither a corrupt size field nor a bomb costs more than the limit.
 */
final class ChunkCodec {
    /** Chunks up to this stated size are decompressed into one buffer of exactly that size. */
    private static final long DIRECT_LIMIT = 64L << 20;
    /** The largest chunk a Java array can hold. */
    static final long MAX_CHUNK = Integer.MAX_VALUE - 8;
    /** Names the limit in messages, so a caller can tell a refused size from a corrupt one. */
    static final String CHUNK_LIMIT = "the chunk limit";

    /**
     * One zstd context per thread: creating a context costs more than compressing a small chunk.
     * The output does not depend on the context's history, only on data and level.
     */
    private static final ThreadLocal<ZstdCompressCtx> COMPRESSOR = ThreadLocal.withInitial(ZstdCompressCtx::new);
    private static final ThreadLocal<ZstdDecompressCtx> DECOMPRESSOR = ThreadLocal.withInitial(ZstdDecompressCtx::new);

    private ChunkCodec() {
    }

    /** Compresses {@code data[0, length)}; {@code level} is the zstd level, or for lz4 0 = fast, 1..17 = high compression. */
    static byte[] compress(Compression compression, int level, byte[] data, int length) {
        switch (compression) {
            case NONE:
                return Arrays.copyOf(data, length);
            case ZSTD: {
                byte[] out = new byte[(int) Zstd.compressBound(length)];
                ZstdCompressCtx context = COMPRESSOR.get();
                context.reset();
                context.setLevel(level);
                int size = context.compressByteArray(out, 0, out.length, data, 0, length);
                return Arrays.copyOf(out, size);
            }
            case LZ4:
                return compressLz4(level, data, length);
            default:
                throw new IllegalStateException("unhandled compression " + compression);
        }
    }

    private static byte[] compressLz4(int level, byte[] data, int length) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream(length / 2 + 64);
        LZ4Factory factory = LZ4Factory.fastestInstance();
        try (LZ4FrameOutputStream out = new LZ4FrameOutputStream(bytes, LZ4FrameOutputStream.BLOCKSIZE.SIZE_64KB,
                length, level <= 0 ? factory.fastCompressor() : factory.highCompressor(level),
                XXHashFactory.fastestInstance().hash32(), LZ4FrameOutputStream.FLG.Bits.BLOCK_INDEPENDENCE,
                LZ4FrameOutputStream.FLG.Bits.CONTENT_SIZE, LZ4FrameOutputStream.FLG.Bits.CONTENT_CHECKSUM)) {
            out.write(data, 0, length);
        } catch (IOException e) {
            throw new UncheckedIOException("lz4 compression into memory failed", e);
        }
        return bytes.toByteArray();
    }

    /**
     * The uncompressed records of {@code chunk}, checked against its stated size, which must not
     * exceed {@code maxChunkBytes}, and, when {@code validateCrc} and the stored CRC is not 0,
     * its CRC. Output is produced as a stream that stops at the stated size, so a chunk that
     * really expands further (a decompression bomb) costs no more than its stated size.
     *
     * @param offset file offset of the Chunk record, for error messages
     */
    static byte[] decompress(Chunk chunk, long offset, boolean validateCrc, long maxChunkBytes)
            throws McapFormatException {
        long size = chunk.uncompressedSize();
        if (size < 0 || size > Math.min(maxChunkBytes, MAX_CHUNK)) {
            throw new McapFormatException("chunk too large", offset, "Chunk",
                    "uncompressed_size <= " + Math.min(maxChunkBytes, MAX_CHUNK) + " bytes (" + CHUNK_LIMIT + ")",
                    Long.toUnsignedString(size));
        }
        byte[] records;
        Compression compression = Compression.fromWireName(chunk.compression());
        if (compression == null) {
            throw new McapFormatException("unsupported compression", offset, "Chunk", "\"\", \"lz4\" or \"zstd\"",
                    "\"" + chunk.compression() + "\"");
        } else if (compression == Compression.NONE) {
            records = chunk.records();
        } else {
            records = expand(compression, chunk.records(), (int) size, offset);
        }
        if (records.length != size) {
            throw new McapFormatException("chunk size mismatch", offset, "Chunk", "uncompressed_size " + size,
                    records.length + " bytes of records");
        }
        if (validateCrc && chunk.uncompressedCrc() != 0) {
            CRC32 crc = new CRC32();
            crc.update(records);
            if (crc.getValue() != chunk.uncompressedCrc()) {
                throw new McapFormatException("CRC mismatch", offset, "Chunk", "uncompressed_crc " + chunk.uncompressedCrc(),
                        "crc " + crc.getValue() + " of the uncompressed records");
            }
        }
        return records;
    }

    private static byte[] expand(Compression compression, byte[] input, int size, long offset) throws McapFormatException {
        try {
            if (compression == Compression.LZ4) {
                // One byte over the stated size reveals an oversized frame as a size mismatch.
                return Lz4FrameDecoder.decode(input, (int) Math.min(MAX_CHUNK, size + 1L), size);
            }
            // One exact buffer only when the stated size is plausible for the input; otherwise grow as data arrives.
            if (size <= DIRECT_LIMIT && size <= Math.max(1 << 20, 64L * input.length)) {
                byte[] out = new byte[size];
                ZstdDecompressCtx context = DECOMPRESSOR.get();
                context.reset();
                int produced = context.decompressByteArray(out, 0, size, input, 0, input.length);
                return produced == size ? out : Arrays.copyOf(out, produced);
            }
            try (InputStream in = new ZstdInputStream(new ByteArrayInputStream(input))) {
                return readAtMost(in, size, input.length);
            }
        } catch (IOException | RuntimeException e) {
            // Decoders report corrupt input through assorted exception types; all of them mean the same here.
            throw new McapFormatException("corrupt " + compression.wireName() + " data", offset, "Chunk",
                    "a valid " + compression.wireName() + " stream of " + size + " bytes", String.valueOf(e.getMessage()));
        }
    }

    /**
     * As much of the start of a compressed stream as decodes, for a chunk cut short by the end of
     * its file (at most {@code size} bytes). Decoders stop with an error where the input ends;
     * whatever they produced before that is returned.
     */
    static byte[] expandPrefix(Compression compression, byte[] input, int size) {
        if (compression == Compression.NONE) {
            return Arrays.copyOf(input, Math.min(size, input.length));
        }
        if (compression == Compression.LZ4) {
            return Lz4FrameDecoder.decodePrefix(input, size);
        }
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        byte[] piece = new byte[1 << 16];
        try (InputStream in = new ZstdInputStream(new ByteArrayInputStream(input))) {
            int n;
            while (out.size() < size && (n = in.read(piece, 0, Math.min(piece.length, size - out.size()))) > 0) {
                out.write(piece, 0, n);
            }
        } catch (IOException | RuntimeException e) {
            // Expected where the input was cut off; keep what came out before.
        }
        return out.toByteArray();
    }

    /** Reads up to {@code size + 1} bytes (one more reveals an oversized stream), growing the buffer as data arrives. */
    private static byte[] readAtMost(InputStream in, int size, int inputLength) throws IOException {
        byte[] out = new byte[(int) Math.min(size + 1L, Math.max(1 << 16, 8L * inputLength))];
        int filled = 0;
        while (filled <= size) {
            if (filled == out.length) {
                out = Arrays.copyOf(out, (int) Math.min(size + 1L, 2L * out.length));
            }
            int n = in.read(out, filled, out.length - filled);
            if (n < 0) {
                break;
            }
            filled += n;
        }
        return filled == out.length ? out : Arrays.copyOf(out, filled);
    }
}
