package spacetow.trace;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;
import java.util.Arrays;
import java.util.concurrent.ConcurrentLinkedQueue;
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
 * skip marker and starts again at 0. A message too large for a quarter of the ring travels as
 * its own array beside the ring, in order, marked by an entry without payload.
 *
 * <p>One producer and one consumer thread (or threads handing the role over through
 * {@link Thread#start} and {@link Thread#join}). Each publishes its position with a release
 * store and reads the other's with a volatile load, so the consumer sees every byte of an entry
 * before its end position, and the producer reuses bytes only after the consumer is done with them.
 */
final class MessageRing {
    /** Entry header: payload length (int; {@link #SKIP} or {@link #LARGE} for a marker), channel id (int), sequence, log time. */
    static final int HEADER = 24;
    private static final int SKIP = -1;
    private static final int LARGE = -2;
    private static final VarHandle INT = MethodHandles.byteArrayViewVarHandle(int[].class, ByteOrder.LITTLE_ENDIAN);
    private static final VarHandle LONG = MethodHandles.byteArrayViewVarHandle(long[].class, ByteOrder.LITTLE_ENDIAN);

    private final byte[] ring;
    private final int mask;
    private final int largeFrom;
    private final ConcurrentLinkedQueue<byte[]> large = new ConcurrentLinkedQueue<>();
    /** Bytes ever published (producer) and ever released (consumer); their difference is the backlog. */
    private final AtomicLong published = new AtomicLong();
    private final AtomicLong released = new AtomicLong();
    private long writePosition;
    private long readPosition;
    private long highWater;

    /** A ring of {@code capacity} bytes, a power of two of at least 1 KiB. */
    MessageRing(int capacity) {
        if (capacity < 1024 || Integer.bitCount(capacity) != 1) {
            throw new IllegalArgumentException("ring capacity must be a power of two >= 1024 but was " + capacity);
        }
        ring = new byte[capacity];
        mask = capacity - 1;
        largeFrom = capacity / 4;
    }

    int capacity() {
        return ring.length;
    }

    /** The largest backlog the producer has seen after publishing, in bytes (producer thread). */
    long highWater() {
        return highWater;
    }

    /** Bytes published and not yet released, as the calling thread sees them. */
    long backlog() {
        return published.get() - released.get();
    }

    /**
     * The space an entry of {@code length} payload bytes needs at the producer's position,
     * including a skip to the ring's start (a large message's entry is its header alone).
     */
    int spaceFor(int length) {
        int entry = entrySize(length);
        int offset = (int) (writePosition & mask);
        int toEnd = ring.length - offset;
        return entry <= toEnd ? entry : toEnd + entry;
    }

    /** True if the producer can publish {@code space} bytes ({@link #spaceFor}) without waiting. */
    boolean hasRoom(int space) {
        return ring.length - (writePosition - released.get()) >= space;
    }

    /**
     * Publishes one message (producer thread); the caller has waited until {@link #hasRoom} of
     * its {@link #spaceFor}. Large payloads are copied into an array of their own.
     */
    void publish(int channelId, long sequence, long logTime, byte[] data, int length) {
        int entry = entrySize(length);
        int offset = (int) (writePosition & mask);
        if (entry > ring.length - offset) {
            INT.set(ring, offset, SKIP);
            writePosition += ring.length - offset;
            offset = 0;
        }
        if (length >= largeFrom) {
            large.add(Arrays.copyOf(data, length));
            writeHeader(LARGE, channelId, sequence, logTime, offset);
        } else {
            writeHeader(length, channelId, sequence, logTime, offset);
            System.arraycopy(data, 0, ring, offset + HEADER, length);
        }
        advance(entry);
    }

    private int entrySize(int length) {
        return length >= largeFrom ? HEADER : align(HEADER + length);
    }

    private void advance(int bytes) {
        writePosition += bytes;
        published.lazySet(writePosition);
        highWater = Math.max(highWater, writePosition - released.get());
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
            } else if (length == LARGE) {
                byte[] data = large.poll();
                reader.message(intAt(offset + 4), longAt(offset + 8), longAt(offset + 16), data, 0, data.length);
                readPosition += HEADER;
                count++;
            } else {
                reader.message(intAt(offset + 4), longAt(offset + 8), longAt(offset + 16), ring, offset + HEADER, length);
                readPosition += align(HEADER + length);
                count++;
            }
            released.lazySet(readPosition);
        }
        return count;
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
