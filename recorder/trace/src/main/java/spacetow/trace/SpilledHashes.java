package spacetow.trace;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;

/**
 * The state hash a re-simulation reached after each update, kept in a scratch file (8 bytes per
 * update, at offset 8 × update) instead of in memory, so that recomputing the hashes of a trace
 * takes the same memory whatever its length. Written once in update order, then read back by
 * update through a one-block window: the conversion asks in file order, which follows the updates,
 * so nearly every lookup is served by the block already read.
 */
final class SpilledHashes implements AutoCloseable {
    private static final int BLOCK_BYTES = 1 << 16;

    private final FileChannel file;
    private final ByteBuffer block = ByteBuffer.allocate(BLOCK_BYTES).order(ByteOrder.LITTLE_ENDIAN);
    /** Updates written so far: the next one written is this one, earlier ones are 0 if skipped. */
    private long written;
    /** The file offset of the block's first byte, or -1 while it holds nothing read back. */
    private long blockStart = -1;

    SpilledHashes(FileChannel file) {
        this.file = file;
    }

    /** Records the hash after {@code update}; updates come in increasing order, skipped ones hash 0. */
    void put(long update, long hash) {
        if (update < written) {
            throw new IllegalStateException("update " + update + " after update " + (written - 1));
        }
        try {
            for (; written < update; written++) {
                append(0);
            }
            append(hash);
            written++;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The hash after {@code update} (0 where none was recorded); {@link #put} is done by then. */
    long get(long update) throws IOException {
        if (update < 0 || update >= written) {
            return 0;
        }
        flush();
        long offset = update * Long.BYTES;
        if (blockStart < 0 || offset < blockStart || offset + Long.BYTES > blockStart + block.limit()) {
            blockStart = offset - offset % BLOCK_BYTES;
            block.clear();
            while (block.hasRemaining() && file.read(block, blockStart + block.position()) > 0) {
                // reads until the block is full or the file ends
            }
            block.flip();
        }
        return block.getLong((int) (offset - blockStart));
    }

    private void append(long hash) throws IOException {
        if (blockStart >= 0) {
            throw new IllegalStateException("hashes are read back already");
        }
        if (!block.hasRemaining()) {
            flush();
        }
        block.putLong(hash);
    }

    /** Writes what {@link #put} buffered, once, before the first read. */
    private void flush() throws IOException {
        if (blockStart >= 0 || block.position() == 0) {
            return;
        }
        block.flip();
        while (block.hasRemaining()) {
            file.write(block);
        }
        block.clear();
    }

    @Override
    public void close() throws IOException {
        file.close();
    }
}
