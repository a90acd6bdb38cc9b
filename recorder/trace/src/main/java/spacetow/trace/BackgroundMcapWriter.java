package spacetow.trace;

import java.io.IOException;
import java.io.InterruptedIOException;
import java.lang.management.ManagementFactory;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.LongAdder;
import java.util.concurrent.locks.LockSupport;
import spacetow.mcap.McapWriter;

/**
 * Hands a recording's messages to a thread of their own ({@link WriterThreads}: a thread kept
 * from an earlier file, or a new one), which builds the chunks, compresses them and writes the
 * file, so the simulating thread only encodes. That thread also keeps the
 * crash-safety promise: a message is in the file (its chunk closed and written) at most
 * {@code flushNanos} of wall time after it was handed over, even while the simulation is slow or
 * stalled. Chunks therefore close by wall time as well as by size, so two recordings of one run
 * may cut their chunks differently; the messages are the same.
 *
 * <p>Handing over is a copy into a {@link MessageRing} of fixed size: no lock, no object, no
 * allocation per message. The writing thread is woken only once a quarter of the ring is waiting,
 * and otherwise collects what is there every {@link #COLLECT_NANOS}, so there is no thread wake-up
 * per message. A full ring makes the simulating thread wait for the writer (back-pressure), so a
 * simulation faster than the disk and the compressor cannot fill the memory. A write failure on
 * the writing thread is kept and thrown to the simulating thread at its next call.
 *
 * <p>The writing thread also does what the simulating thread would otherwise wait for: it opens
 * the file and writes its opening records ({@link Opening}: header, metadata, schemas, channels,
 * the scene) and flushes them while the caller builds its simulation, and after the footer it
 * completes the file ({@link Completion}: syncs it to the disk, then puts it in place).
 * {@link #awaitOpened} (called before the first update is simulated, and by the first
 * {@link #write} at the latest) returns once the opening is in the file.
 */
final class BackgroundMcapWriter implements AutoCloseable {
    /** The ring's size: four chunks of the default size, allocated once per recording. */
    static final int RING_BYTES = 1 << 20;
    private static final long COLLECT_NANOS = 50_000_000L;
    /** How long a producer waiting for room sleeps before it looks again (it is also woken). */
    private static final long ROOM_POLL_NANOS = 1_000_000L;

    /** On the writing thread, before any message: the file's writer, with the records that open the file written to it. */
    interface Opening {
        McapWriter open() throws IOException;
    }

    /**
     * Completes the file once its footer is written, on the writing thread: makes it durable (an
     * fsync) and puts it in place, so the caller has neither to wait for the disk nor to spend
     * its own time on the system calls.
     */
    interface Completion {
        /** Nothing to do: the caller completes the file itself, or it need not be. */
        Completion NONE = () -> {
        };

        void complete() throws IOException;
    }

    /** Made by the writing thread ({@link Opening}), as is the ring; the producer uses neither before {@link #awaitOpened}. */
    private McapWriter mcap;
    private final Opening opening;
    private final Completion completion;
    private final long flushNanos;
    private final int ringBytes;
    private MessageRing ring;
    private final long wakeBytes;
    /** The thread writing this file ({@link WriterThreads}), once it has started; it may write other files afterwards. */
    private volatile Thread writer;
    /** Counted down when the writing of this file has ended, completed or failed. */
    private final CountDownLatch done = new CountDownLatch(1);
    /** CPU time the writing threads spent on every file written so far, for {@code bench record} (a counter only: it changes nothing). */
    private static final LongAdder WRITER_CPU_NANOS = new LongAdder();

    private final CountDownLatch started = new CountDownLatch(1);
    /** Whether the producer has seen the opening written ({@link #awaitOpened}); the producer's own. */
    private boolean opened;
    /** Set by {@link #finish}: the file is to be completed (not by {@link #close} after a failure). */
    private volatile boolean complete;
    private volatile boolean writerParked;
    private volatile Thread waitingProducer;
    private volatile boolean finishRequested;
    private volatile IOException failure;

    /**
     * Hands the file to a writing thread, which first makes the ring and the file's writer through
     * {@code opening} (the records before any message written to it) and flushes, which
     * {@link #awaitOpened} waits for; from then on only this class writes the file. After
     * {@link #finish} has written the footer the thread calls {@code completion}.
     */
    BackgroundMcapWriter(long flushNanos, Opening opening, Completion completion) {
        this(flushNanos, opening, completion, RING_BYTES);
    }

    BackgroundMcapWriter(long flushNanos, Opening opening, int ringBytes) {
        this(flushNanos, opening, Completion.NONE, ringBytes);
    }

    private BackgroundMcapWriter(long flushNanos, Opening opening, Completion completion, int ringBytes) {
        this.opening = opening;
        this.completion = completion;
        this.flushNanos = flushNanos;
        this.ringBytes = ringBytes;
        this.wakeBytes = ringBytes / 4;
        WriterThreads.executor().execute(this::run);
    }

    /**
     * Hands over one message: {@code length} bytes of {@code data}, copied before this returns, so
     * the caller reuses its buffer (one longer than a quarter of the ring in pieces, each as soon as
     * there is room for it). Waits while the ring is full.
     */
    void write(int channelId, long sequence, long logTime, byte[] data, int length) throws IOException {
        if (!opened) {
            awaitOpened();
        }
        checkFailure();
        int from = 0;
        do {
            int piece = ring.pieceOf(length - from);
            int space = ring.spaceFor(piece);
            if (!ring.hasRoom(space)) {
                awaitRoom(space);
            }
            ring.publish(channelId, sequence, logTime, data, from, piece, from + piece == length);
            from += piece;
            // The ring's own view of the backlog first: it is no volatile read while the writer keeps up.
            if (ring.backlogAtLeast(wakeBytes) && writerParked) {
                wakeWriter();
            }
        } while (from < length);
    }

    /** The CPU time the writing threads spent on the files whose writing has ended, in nanoseconds. */
    static long writerCpuNanos() {
        return WRITER_CPU_NANOS.sum();
    }

    /** The largest backlog the ring held, in bytes: never more than {@link #ringBytes()}. */
    long highWater() {
        return ring.highWater();
    }

    int ringBytes() {
        return ringBytes;
    }

    /** Writes every message handed over, then the summary and footer, and completes the file; returns once it is complete. */
    void finish() throws IOException {
        checkFailure();
        complete = true;
        requestFinish();
        join();
        checkFailure();
    }

    /** Ends the writing thread (completing the file if it can) and closes the stream. */
    @Override
    public void close() throws IOException {
        try {
            requestFinish();
            join();
        } finally {
            // Null only when the opening failed before the writer was made: the caller closes its stream.
            if (mcap != null) {
                mcap.close();
            }
        }
    }

    private void requestFinish() {
        finishRequested = true;
        wakeWriter();
    }

    /**
     * Wakes the writing thread if it is parked on this file. Before it has started there is no one
     * to wake (it looks at the ring and {@link #finishRequested} before it first parks); a wake-up
     * that reaches it after this file is done only makes another file's writer look once more.
     */
    private void wakeWriter() {
        Thread thread = writer;
        if (thread != null) {
            LockSupport.unpark(thread);
        }
    }

    private void awaitRoom(int space) throws IOException {
        waitingProducer = Thread.currentThread();
        try {
            while (!ring.hasRoom(space)) {
                checkFailure();
                if (done.getCount() == 0) {
                    throw new IOException("trace writer stopped with messages still to write");
                }
                wakeWriter();
                LockSupport.parkNanos(this, ROOM_POLL_NANOS);
                if (Thread.interrupted()) {
                    Thread.currentThread().interrupt();
                    throw new InterruptedIOException("interrupted while writing the trace");
                }
            }
        } finally {
            waitingProducer = null;
        }
    }

    private void run() {
        writer = Thread.currentThread();
        long cpu0 = ManagementFactory.getThreadMXBean().getCurrentThreadCpuTime();
        try {
            write();
        } finally {
            WRITER_CPU_NANOS.add(ManagementFactory.getThreadMXBean().getCurrentThreadCpuTime() - cpu0);
            writer = null;
            done.countDown();
        }
    }

    /** The writing thread's work for this file: the opening, every message, the footer and the completion. */
    private void write() {
        long deadline = 0;
        boolean unflushed = false;
        try {
            // Made here, not by the caller: zeroing the ring and the writer's buffers stays off its thread.
            ring = new MessageRing(ringBytes);
            mcap = opening.open();
            McapWriter file = mcap;
            MessageRing.Reader<IOException> toFile = (channel, sequence, logTime, data, offset, length) ->
                    file.writeMessage(channel, sequence, logTime, logTime, data, offset, length);
            mcap.flush();
            started.countDown();
            while (true) {
                // Read before draining: everything handed over before finish() was asked is then drained.
                boolean finishing = finishRequested;
                int written = ring.drain(toFile);
                Thread producer = waitingProducer;
                if (producer != null) {
                    LockSupport.unpark(producer);
                }
                if (written > 0 && !unflushed) {
                    unflushed = true;
                    deadline = System.nanoTime() + flushNanos - COLLECT_NANOS;
                }
                if (finishing) {
                    mcap.finish();
                    if (complete) {
                        completion.complete();
                    }
                    return;
                }
                if (unflushed && System.nanoTime() - deadline >= 0) {
                    mcap.flush();
                    unflushed = false;
                }
                long wait = unflushed ? Math.min(COLLECT_NANOS, deadline - System.nanoTime()) : COLLECT_NANOS;
                park(wait);
            }
        } catch (IOException | RuntimeException e) {
            // Any failure, the opening's included: a producer waiting in awaitOpened must hear of it, not wait forever.
            failure = e instanceof IOException io ? io : new IOException(e.getMessage(), e);
            started.countDown();
            Thread producer = waitingProducer;
            if (producer != null) {
                LockSupport.unpark(producer);
            }
        }
    }

    /** Sleeps up to {@code nanos} unless a quarter of the ring is waiting or finish is asked (a missed wake-up costs one wait). */
    private void park(long nanos) throws InterruptedIOException {
        writerParked = true;
        if (nanos > 0 && ring.backlog() < wakeBytes && !finishRequested) {
            LockSupport.parkNanos(this, nanos);
        }
        writerParked = false;
        if (Thread.interrupted()) {
            throw new InterruptedIOException("trace writer interrupted");
        }
    }

    /**
     * Returns once the opening records are written and flushed (in the operating system's hands,
     * so a process killed from then on leaves them in the file); a failure to write them is thrown
     * here. The producer's thread only.
     */
    void awaitOpened() throws IOException {
        if (opened) {
            return;
        }
        try {
            started.await();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new InterruptedIOException("interrupted while starting the trace");
        }
        checkFailure();
        opened = true;
    }

    private void join() throws IOException {
        try {
            done.await();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new InterruptedIOException("interrupted while finishing the trace");
        }
    }

    private void checkFailure() throws IOException {
        IOException e = failure;
        if (e != null) {
            throw e;
        }
    }
}
