package spacetow.trace;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;
import java.util.Arrays;
import java.util.concurrent.atomic.AtomicLong;

/**
 * Encoded messages on their way from the thread that encodes them to the thread that writes them:
 * one byte ring of fixed capacity that the producer copies each message into (a 24-byte entry
 * header, channel, sequence and log time, then the payload, 8-byte aligned) and the consumer
 * reads in place, so handing a message over allocates nothing and builds no object. Space is
 * returned as the consumer moves past it. A full ring makes the producer wait: a writer slower
 * than the simulation slows the simulation down instead of growing the memory.
 *
 * <p>An entry never wraps: one that does not fit before the end of the ring is preceded by a
 * skip marker and starts again at 0. A message longer than a quarter of the ring (a Foxglove
 * scene of a thousand bodies) travels in pieces of a quarter, each its own entry published as
 * room frees up, and the consumer joins them in a buffer of its own before handing the message
 * on: the producer allocates nothing for it either, and the backlog stays within the ring.
 *
 * <p>One producer and one consumer thread (or threads handing the role over through
 * {@link Thread#start} and {@link Thread#join}). Each publishes its position with a release
 * store and reads the other's with a volatile load, so the consumer sees every byte of an entry
 * before its end position, and the producer reuses bytes only after the consumer is done with them.
 * The producer keeps the consumer's position as it last read it and reads it again only when that
 * leaves too little room (or to decide whether to wake the consumer): the position only grows, so
 * the kept one is never past the real one, and a message the kept one has room for has room. The
 * consumer writes that position once per message it drains, so reading it per message published
 * would fetch its cache line from the other core during every drain.
 */
final class MessageRing {
    /**
     * Entry header: payload length (int; {@link #SKIP} for a skip marker, {@link #PIECE} - n for n
     * bytes of a message whose rest follows in the next entries), channel id (int), sequence, log time.
     */
    static final int HEADER = 24;
    private static final int SKIP = -1;
    private static final int PIECE = -2;
    private static final VarHandle INT = MethodHandles.byteArrayViewVarHandle(int[].class, ByteOrder.LITTLE_ENDIAN);
    private static final VarHandle LONG = MethodHandles.byteArrayViewVarHandle(long[].class, ByteOrder.LITTLE_ENDIAN);

    private final byte[] ring;
    private final int mask;
    private final int maxPiece;
    /** Bytes ever published (producer) and ever released (consumer); their difference is the backlog. */
    private final AtomicLong published = new AtomicLong();
    private final AtomicLong released = new AtomicLong();
    private long writePosition;
    /** The producer's: {@link #released} as it last read it, never more than it is now. */
    private long releasedSeen;
    private long readPosition;
    private long highWater;
    /** The consumer's: the pieces of a message read so far, and their length. */
    private byte[] joined = new byte[0];
    private int joinedLength;

    /** A ring of {@code capacity} bytes, a power of two of at least 1 KiB. */
    MessageRing(int capacity) {
        if (capacity < 1024 || Integer.bitCount(capacity) != 1) {
            throw new IllegalArgumentException("ring capacity must be a power of two >= 1024 but was " + capacity);
        }
        ring = new byte[capacity];
        mask = capacity - 1;
        maxPiece = capacity / 4;
    }

    int capacity() {
        return ring.length;
    }

    /**
     * The largest backlog the producer has seen after publishing, in bytes (producer thread), as
     * the consumer's position it kept gave it: at most what it was then, never more than the ring.
     */
    long highWater() {
        return highWater;
    }

    /** Bytes published and not yet released, as the calling thread sees them. */
    long backlog() {
        return published.get() - released.get();
    }

    /** The payload of the next entry of a message with {@code remaining} bytes still to publish: all of them, or a quarter of the ring. */
    int pieceOf(int remaining) {
        return Math.min(remaining, maxPiece);
    }

    /**
     * The space an entry of {@code length} payload bytes ({@link #pieceOf}) needs at the
     * producer's position, including a skip to the ring's start.
     */
    int spaceFor(int length) {
        int entry = entrySize(length);
        int offset = (int) (writePosition & mask);
        int toEnd = ring.length - offset;
        return entry <= toEnd ? entry : toEnd + entry;
    }

    /** True if the producer can publish {@code space} bytes ({@link #spaceFor}) without waiting. */
    boolean hasRoom(int space) {
        return ring.length - (writePosition - releasedSeen) >= space
                || ring.length - (writePosition - (releasedSeen = released.get())) >= space;
    }

    /**
     * True if at least {@code bytes} are published and not yet released (producer thread): asked
     * of the kept consumer position first, which can only overstate the backlog, and then again of
     * the consumer's position now.
     */
    boolean backlogAtLeast(long bytes) {
        return writePosition - releasedSeen >= bytes && writePosition - (releasedSeen = released.get()) >= bytes;
    }

    /**
     * Publishes {@code length} bytes of {@code data} from {@code from} (producer thread): a whole
     * message, or one piece of it ({@link #pieceOf}) with {@code last} false until its last piece.
     * The caller has waited until {@link #hasRoom} of its {@link #spaceFor}.
     */
    void publish(int channelId, long sequence, long logTime, byte[] data, int from, int length, boolean last) {
        int entry = entrySize(length);
        int offset = (int) (writePosition & mask);
        if (entry > ring.length - offset) {
            INT.set(ring, offset, SKIP);
            writePosition += ring.length - offset;
            offset = 0;
        }
        writeHeader(last ? length : PIECE - length, channelId, sequence, logTime, offset);
        System.arraycopy(data, from, ring, offset + HEADER, length);
        advance(entry);
    }

    private static int entrySize(int length) {
        return align(HEADER + length);
    }

    private void advance(int bytes) {
        writePosition += bytes;
        published.lazySet(writePosition);
        highWater = Math.max(highWater, writePosition - releasedSeen);
    }

    /** What the consumer is given for each message: read its payload before returning. */
    interface Reader<E extends Exception> {
        void message(int channelId, long sequence, long logTime, byte[] data, int offset, int length) throws E;
    }

    /**
     * Hands every message published so far to {@code reader} in order, releasing each one's space
     * after it (consumer thread). Returns the number of messages read.
     */
    <E extends Exception> int drain(Reader<E> reader) throws E {
        long end = published.get();
        int count = 0;
        while (readPosition < end) {
            int offset = (int) (readPosition & mask);
            int length = intAt(offset);
            if (length == SKIP) {
                readPosition += ring.length - offset;
            } else if (length <= PIECE) {
                join(offset + HEADER, PIECE - length);
                readPosition += entrySize(PIECE - length);
            } else if (joinedLength > 0) {
                join(offset + HEADER, length);
                reader.message(intAt(offset + 4), longAt(offset + 8), longAt(offset + 16), joined, 0, joinedLength);
                joinedLength = 0;
                readPosition += entrySize(length);
                count++;
            } else {
                reader.message(intAt(offset + 4), longAt(offset + 8), longAt(offset + 16), ring, offset + HEADER, length);
                readPosition += entrySize(length);
                count++;
            }
            released.lazySet(readPosition);
        }
        return count;
    }

    /** Appends a piece's payload to the message being joined (consumer thread; the buffer grows, then is reused). */
    private void join(int at, int length) {
        if (joined.length < joinedLength + length) {
            joined = Arrays.copyOf(joined, Math.max(joinedLength + length, 2 * joined.length));
        }
        System.arraycopy(ring, at, joined, joinedLength, length);
        joinedLength += length;
    }

    private void writeHeader(int length, int channelId, long sequence, long logTime, int offset) {
        INT.set(ring, offset, length);
        INT.set(ring, offset + 4, channelId);
        LONG.set(ring, offset + 8, sequence);
        LONG.set(ring, offset + 16, logTime);
    }

    private static int align(int bytes) {
        return (bytes + 7) & ~7;
    }

    private int intAt(int at) {
        return (int) INT.get(ring, at);
    }

    private long longAt(int at) {
        return (long) LONG.get(ring, at);
    }
}
