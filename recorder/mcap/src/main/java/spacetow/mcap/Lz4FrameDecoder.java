package spacetow.mcap;

import java.util.Arrays;
import net.jpountz.xxhash.XXHash32;
import net.jpountz.xxhash.XXHashFactory;

/**
 * Decodes the LZ4 frame format (lz4 Frame Format Description 1.6.x) into one buffer, with
 * independent or linked blocks, optional block and content checksums, optional content size and
 * concatenated or skippable frames. Linked blocks (the default of the reference {@code lz4} tool
 * and of Python's {@code lz4.frame}, which the official Python MCAP writer uses) may copy from the
 * 64 KiB before their start; decoding the whole chunk into one buffer keeps that history at hand.
 *
 * <p>The output never grows past {@code limit}: a frame that would expand further is refused as
 * soon as it tries, so the memory spent is bounded by the limit, not by what the data claims.
 * Every malformation is an {@link IllegalArgumentException} with a reason; {@link ChunkCodec}
 * turns it into a located {@link McapFormatException}.
 */
final class Lz4FrameDecoder {
    private static final int MAGIC = 0x184D2204;
    private static final int SKIPPABLE_MASK = 0xFFFFFFF0;
    private static final int SKIPPABLE = 0x184D2A50;
    private static final int MIN_MATCH = 4;
    private static final XXHash32 XXHASH = XXHashFactory.fastestInstance().hash32();

    private final byte[] in;
    private final int limit;
    private int position;
    /** Read position inside the block being decoded. */
    private int cursor;
    private byte[] out;
    private int produced;

    private Lz4FrameDecoder(byte[] in, int limit, int expected) {
        this.in = in;
        this.limit = limit;
        this.out = new byte[Math.min(limit, Math.max(expected, 1 << 16))];
    }

    /**
     * Every frame of {@code input}, decoded; at most {@code limit} bytes. {@code expected} (the
     * stated size, at most the limit) only sizes the first buffer.
     */
    static byte[] decode(byte[] input, int limit, int expected) {
        Lz4FrameDecoder decoder = new Lz4FrameDecoder(input, limit, Math.min(expected, limit));
        while (decoder.position < input.length) {
            decoder.frame();
        }
        return decoder.produced == decoder.out.length ? decoder.out : Arrays.copyOf(decoder.out, decoder.produced);
    }

    /**
     * As much of {@code input} as decodes, at most {@code limit} bytes: for a frame cut short,
     * the output of the blocks before the cut.
     */
    static byte[] decodePrefix(byte[] input, int limit) {
        Lz4FrameDecoder decoder = new Lz4FrameDecoder(input, limit, 0);
        try {
            while (decoder.position < input.length) {
                decoder.frame();
            }
        } catch (IllegalArgumentException e) {
            // Expected where the input was cut off; keep what came out before.
        }
        return Arrays.copyOf(decoder.out, decoder.produced);
    }

    private void frame() {
        int magic = int32("frame magic");
        if ((magic & SKIPPABLE_MASK) == SKIPPABLE) {
            skip(uint32("skippable frame size"));
            return;
        }
        if (magic != MAGIC) {
            throw new IllegalArgumentException("bad LZ4 frame magic 0x" + Integer.toHexString(magic) + " at byte "
                    + (position - 4));
        }
        int descriptorStart = position;
        int flags = u8();
        int blockDescriptor = u8();
        if ((flags >>> 6) != 1) {
            throw new IllegalArgumentException("unsupported LZ4 frame version " + (flags >>> 6));
        }
        if ((flags & 0x01) != 0) {
            throw new IllegalArgumentException("LZ4 frames with a dictionary are not supported");
        }
        boolean independent = (flags & 0x20) != 0;
        boolean blockChecksum = (flags & 0x10) != 0;
        boolean contentSize = (flags & 0x08) != 0;
        boolean contentChecksum = (flags & 0x04) != 0;
        int maxBlock = 1 << (8 + 2 * ((blockDescriptor >>> 4) & 7));
        if (((blockDescriptor >>> 4) & 7) < 4) {
            throw new IllegalArgumentException("bad LZ4 block maximum size code " + ((blockDescriptor >>> 4) & 7));
        }
        long statedSize = contentSize ? int64("content size") : -1;
        int headerChecksum = u8();
        int actual = (XXHASH.hash(in, descriptorStart, position - 1 - descriptorStart, 0) >>> 8) & 0xFF;
        if (headerChecksum != actual) {
            throw new IllegalArgumentException("LZ4 frame header checksum " + headerChecksum + " but the header hashes to "
                    + actual);
        }
        int frameStart = produced;
        blocks(independent, blockChecksum, maxBlock);
        if (statedSize >= 0 && statedSize != produced - frameStart) {
            throw new IllegalArgumentException("LZ4 frame states content size " + statedSize + " but holds "
                    + (produced - frameStart) + " bytes");
        }
        if (contentChecksum) {
            int stored = int32("content checksum");
            int hashed = XXHASH.hash(out, frameStart, produced - frameStart, 0);
            if (stored != hashed) {
                throw new IllegalArgumentException("LZ4 content checksum mismatch");
            }
        }
    }

    private void blocks(boolean independent, boolean blockChecksum, int maxBlock) {
        while (true) {
            int word = int32("block size");
            if (word == 0) {
                return;
            }
            boolean stored = word < 0;
            int size = word & 0x7FFFFFFF;
            if (size > maxBlock) {
                throw new IllegalArgumentException("LZ4 block of " + size + " bytes exceeds the frame's maximum " + maxBlock);
            }
            int start = position;
            skip(size);
            if (blockChecksum && int32("block checksum") != XXHASH.hash(in, start, size, 0)) {
                throw new IllegalArgumentException("LZ4 block checksum mismatch");
            }
            if (stored) {
                reserve(size);
                System.arraycopy(in, start, out, produced, size);
                produced += size;
            } else {
                block(start, start + size, independent ? produced : 0);
            }
        }
    }

    /**
     * Decodes one compressed block of {@code in[from, to)}: sequences of literals and a match
     * (offset back into the output, at least 4 bytes), the last sequence literals only. Matches
     * may reach back to {@code historyStart} (this block's start for independent blocks, the
     * whole output so far for linked ones).
     */
    private void block(int from, int to, int historyStart) {
        cursor = from;
        while (true) {
            if (cursor >= to) {
                throw new IllegalArgumentException("LZ4 block ends inside a sequence");
            }
            int token = in[cursor++] & 0xFF;
            int literals = length(token >>> 4, to);
            if (literals > to - cursor) {
                throw new IllegalArgumentException("LZ4 literals run past the block");
            }
            reserve(literals);
            System.arraycopy(in, cursor, out, produced, literals);
            produced += literals;
            cursor += literals;
            if (cursor == to) {
                return;
            }
            if (to - cursor < 2) {
                throw new IllegalArgumentException("LZ4 block ends inside a match offset");
            }
            int offset = (in[cursor] & 0xFF) | (in[cursor + 1] & 0xFF) << 8;
            cursor += 2;
            if (offset == 0 || offset > produced - historyStart) {
                throw new IllegalArgumentException("LZ4 match offset " + offset + " reaches before the data");
            }
            copyMatch(offset, length(token & 0x0F, to) + MIN_MATCH);
        }
    }

    /** A length field: the token's 4 bits, then while they are all ones, bytes added until one is not 255. */
    private int length(int nibble, int to) {
        long length = nibble;
        if (nibble == 15) {
            int b;
            do {
                if (cursor >= to) {
                    throw new IllegalArgumentException("LZ4 block ends inside a length");
                }
                b = in[cursor++] & 0xFF;
                length += b;
                if (length > limit) {
                    throw new IllegalArgumentException("LZ4 data expands beyond " + limit + " bytes");
                }
            } while (b == 255);
        }
        return (int) length;
    }

    private void copyMatch(int offset, int length) {
        reserve(length);
        int source = produced - offset;
        if (offset >= length) {
            System.arraycopy(out, source, out, produced, length);
        } else {
            // Overlapping copy: each byte may be one this very match wrote.
            for (int i = 0; i < length; i++) {
                out[produced + i] = out[source + i];
            }
        }
        produced += length;
    }

    /** Room for {@code more} bytes of output, or a refusal once the limit would be passed. */
    private void reserve(int more) {
        long needed = (long) produced + more;
        if (needed > limit) {
            throw new IllegalArgumentException("LZ4 data expands beyond " + limit + " bytes");
        }
        if (needed > out.length) {
            out = Arrays.copyOf(out, (int) Math.min(limit, Math.max(needed, 2L * out.length)));
        }
    }

    private void skip(long count) {
        if (count > in.length - position) {
            throw new IllegalArgumentException("LZ4 data ends " + (count - (in.length - position)) + " bytes early");
        }
        position += (int) count;
    }

    private int u8() {
        skip(1);
        return in[position - 1] & 0xFF;
    }

    private int int32(String what) {
        if (in.length - position < 4) {
            throw new IllegalArgumentException("LZ4 data ends inside the " + what);
        }
        int value = (in[position] & 0xFF) | (in[position + 1] & 0xFF) << 8 | (in[position + 2] & 0xFF) << 16
                | (in[position + 3] & 0xFF) << 24;
        position += 4;
        return value;
    }

    private long uint32(String what) {
        return int32(what) & 0xFFFFFFFFL;
    }

    private long int64(String what) {
        long low = uint32(what);
        return uint32(what) << 32 | low;
    }
}
