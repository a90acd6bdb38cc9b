package spacetow.mcap;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.SplittableRandom;
import net.jpountz.xxhash.XXHashFactory;
import org.junit.jupiter.api.Test;

/**
 * The LZ4 frame decoder against frames from lz4-java (independent blocks, what our writer makes)
 * and hand-made frames for what lz4-java cannot write: a linked block whose match reaches back
 * into the block before it, as the reference lz4 library and Python's lz4.frame write by default.
 * The official Python writer's files are checked by recorder/mcap/src/test/interop/check-official-writer.sh.
 */
class Lz4FrameDecoderTest {
    private static final byte[] FIRST_BLOCK = "0123456789abcdefghijklmnopqrstuvwxyz".getBytes(StandardCharsets.US_ASCII);

    @Test
    void decodesOurWritersFramesOfEverySize() {
        SplittableRandom random = new SplittableRandom(7);
        for (int size : new int[] {0, 1, 15, 65_536, 65_537, 300_000, 1 << 20}) {
            byte[] data = new byte[size];
            for (int i = 0; i < size; i++) {
                data[i] = (byte) (random.nextInt(4) == 0 ? random.nextInt(256) : i / 97);
            }
            for (int level : new int[] {0, 9}) {
                byte[] frame = ChunkCodec.compress(Compression.LZ4, level, data, size);
                assertArrayEquals(data, Lz4FrameDecoder.decode(frame, size, size), "size " + size + " level " + level);
            }
        }
    }

    @Test
    void linkedBlockCopiesFromThePreviousBlock() {
        byte[] decoded = Lz4FrameDecoder.decode(frame(false), 1000, 0);
        assertArrayEquals(expectedLinkedOutput(), decoded);
    }

    @Test
    void independentBlockMayNotReachBeforeItsStart() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> Lz4FrameDecoder.decode(frame(true), 1000, 0));
        assertTrue(e.getMessage().contains("reaches before the data"), e.getMessage());
    }

    @Test
    void outputStopsAtTheLimit() {
        byte[] zeros = new byte[1 << 20];
        byte[] frame = ChunkCodec.compress(Compression.LZ4, 0, zeros, zeros.length);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> Lz4FrameDecoder.decode(frame, 100_000, 100_000));
        assertTrue(e.getMessage().contains("expands beyond 100000 bytes"), e.getMessage());
    }

    @Test
    void contentChecksumIsChecked() {
        byte[] data = "checked content, checked content".getBytes(StandardCharsets.US_ASCII);
        byte[] frame = ChunkCodec.compress(Compression.LZ4, 0, data, data.length);
        frame[frame.length - 1] ^= 1;
        assertThrows(IllegalArgumentException.class, () -> Lz4FrameDecoder.decode(frame, 1000, data.length));
    }

    @Test
    void frameCutShortGivesItsWholeBlocks() {
        byte[] frame = frame(false);
        byte[] cut = java.util.Arrays.copyOf(frame, frame.length - 6);
        assertArrayEquals(FIRST_BLOCK, Lz4FrameDecoder.decodePrefix(cut, 1000));
    }

    /** The first block stored, then "!" and 18 bytes copied from 30 back (into the first block), then "end.". */
    private static byte[] expectedLinkedOutput() {
        String first = new String(FIRST_BLOCK, StandardCharsets.US_ASCII);
        String copied = (first + "!").substring(first.length() + 1 - 30, first.length() + 1 - 30 + 18);
        return (first + "!" + copied + "end.").getBytes(StandardCharsets.US_ASCII);
    }

    /** A frame of two blocks: the first stored uncompressed, the second a match into the first. */
    private static byte[] frame(boolean independent) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        writeInt(out, 0x184D2204);
        int flags = 0x40 | (independent ? 0x20 : 0);
        int blockDescriptor = 0x40;
        byte[] descriptor = {(byte) flags, (byte) blockDescriptor};
        out.write(flags);
        out.write(blockDescriptor);
        out.write((XXHashFactory.fastestInstance().hash32().hash(descriptor, 0, 2, 0) >>> 8) & 0xFF);
        writeInt(out, FIRST_BLOCK.length | 0x80000000);
        out.writeBytes(FIRST_BLOCK);
        ByteArrayOutputStream block = new ByteArrayOutputStream();
        block.write(1 << 4 | (18 - 4));
        block.write('!');
        block.write(30);
        block.write(0);
        block.write(4 << 4);
        block.writeBytes("end.".getBytes(StandardCharsets.US_ASCII));
        writeInt(out, block.size());
        out.writeBytes(block.toByteArray());
        writeInt(out, 0);
        return out.toByteArray();
    }

    private static void writeInt(ByteArrayOutputStream out, int value) {
        for (int i = 0; i < 4; i++) {
            out.write(value >>> (8 * i));
        }
    }
}
