package spacetow.trace;

import java.io.IOException;
import java.io.InterruptedIOException;
import java.io.UncheckedIOException;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.TimeUnit;
import spacetow.mcap.McapWriter;
import spacetow.mcap.Message;

/**
 * Hands a recording's messages to a thread of their own, which builds the chunks, compresses
 * them and writes the file, so the simulating thread only encodes. That thread also keeps the
 * crash-safety promise: a message is in the file (its chunk closed and written) at most
 * {@code flushNanos} of wall time after it was handed over, even while the simulation is slow or
 * stalled. Chunks therefore close by wall time as well as by size, so two recordings of one run
 * may cut their chunks differently; the messages are the same.
 *
 * <p>The queue is bounded: a simulation faster than the disk waits for it rather than filling
 * the memory. A write failure on the writing thread is kept and thrown to the simulating thread
 * at its next call.
 */
final class BackgroundMcapWriter implements AutoCloseable {
    private static final Object FINISH = new Object();
    private static final int QUEUE_MESSAGES = 1 << 14;

    private final McapWriter mcap;
    private final long flushNanos;
    private final BlockingQueue<Object> queue = new ArrayBlockingQueue<>(QUEUE_MESSAGES);
    private final Thread thread;
    private volatile IOException failure;
    private boolean finishSent;

    /** Takes over {@code mcap}, whose header, schemas and channels are written: from now on only this class writes it. */
    BackgroundMcapWriter(McapWriter mcap, long flushNanos) {
        this.mcap = mcap;
        this.flushNanos = flushNanos;
        this.thread = new Thread(this::run, "trace-writer");
        thread.setDaemon(true);
        thread.start();
    }

    void write(Message message) throws IOException {
        checkFailure();
        put(message);
    }

    /** Writes every message handed over, then the summary and footer; returns once the file is complete. */
    void finish() throws IOException {
        checkFailure();
        if (!finishSent) {
            finishSent = true;
            put(FINISH);
        }
        join();
        checkFailure();
    }

    /** Ends the writing thread (completing the file if it can) and closes the stream. */
    @Override
    public void close() throws IOException {
        try {
            if (!finishSent) {
                finishSent = true;
                put(FINISH);
            }
            join();
        } finally {
            mcap.close();
        }
    }

    private void run() {
        long deadline = 0;
        boolean unflushed = false;
        try {
            while (true) {
                Object item = unflushed ? queue.poll(deadline - System.nanoTime(), TimeUnit.NANOSECONDS) : queue.take();
                if (item == FINISH) {
                    mcap.finish();
                    return;
                }
                if (item != null) {
                    mcap.writeMessage((Message) item);
                    if (!unflushed) {
                        unflushed = true;
                        deadline = System.nanoTime() + flushNanos;
                    }
                }
                if (unflushed && System.nanoTime() - deadline >= 0) {
                    mcap.flush();
                    unflushed = false;
                }
            }
        } catch (IOException | UncheckedIOException | IllegalArgumentException | IllegalStateException e) {
            failure = e instanceof IOException io ? io : new IOException(e.getMessage(), e);
            drainUntilFinish();
        } catch (InterruptedException e) {
            failure = new InterruptedIOException("trace writer interrupted");
        }
    }

    /** After a failure: keeps taking messages so the simulating thread never blocks, until it finishes. */
    private void drainUntilFinish() {
        try {
            while (queue.take() != FINISH) {
                continue;
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void put(Object item) throws IOException {
        try {
            queue.put(item);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new InterruptedIOException("interrupted while writing the trace");
        }
    }

    private void join() throws IOException {
        try {
            thread.join();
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
