package spacetow.trace;

import java.io.IOException;
import java.io.InterruptedIOException;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.List;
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
 * <p>Handing over costs the simulating thread an uncontended lock and a list append: the writing
 * thread is woken only for a full batch, and otherwise collects what is waiting every
 * {@link #COLLECT_NANOS}, so there is no thread wake-up per message. The backlog is bounded: a
 * simulation faster than the disk waits for it rather than filling the memory. A write failure on
 * the writing thread is kept and thrown to the simulating thread at its next call.
 */
final class BackgroundMcapWriter implements AutoCloseable {
    private static final int BATCH = 4096;
    private static final int MAX_BACKLOG = 64 * BATCH;
    private static final long COLLECT_NANOS = 50_000_000L;

    private final McapWriter mcap;
    private final long flushNanos;
    private final Object lock = new Object();
    private List<Message> waiting = new ArrayList<>(BATCH);
    private boolean finishRequested;
    private final Thread thread;
    private volatile IOException failure;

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
        synchronized (lock) {
            while (waiting.size() >= MAX_BACKLOG && failure == null) {
                awaitDrain();
            }
            waiting.add(message);
            if (waiting.size() == BATCH) {
                lock.notifyAll();
            }
        }
    }

    /** Writes every message handed over, then the summary and footer; returns once the file is complete. */
    void finish() throws IOException {
        checkFailure();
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
            mcap.close();
        }
    }

    private void requestFinish() {
        synchronized (lock) {
            finishRequested = true;
            lock.notifyAll();
        }
    }

    private void run() {
        List<Message> batch = new ArrayList<>(BATCH);
        long deadline = 0;
        boolean unflushed = false;
        try {
            while (true) {
                boolean finishing;
                synchronized (lock) {
                    long wait = unflushed ? Math.min(COLLECT_NANOS, deadline - System.nanoTime()) : COLLECT_NANOS;
                    if (waiting.size() < BATCH && !finishRequested && wait > 0) {
                        lock.wait(wait / 1_000_000L, (int) (wait % 1_000_000L));
                    }
                    List<Message> taken = waiting;
                    waiting = batch;
                    batch = taken;
                    finishing = finishRequested;
                    lock.notifyAll();
                }
                for (Message message : batch) {
                    mcap.writeMessage(message);
                }
                if (!batch.isEmpty() && !unflushed) {
                    unflushed = true;
                    deadline = System.nanoTime() + flushNanos - COLLECT_NANOS;
                }
                batch.clear();
                if (finishing) {
                    mcap.finish();
                    return;
                }
                if (unflushed && System.nanoTime() - deadline >= 0) {
                    mcap.flush();
                    unflushed = false;
                }
            }
        } catch (IOException | UncheckedIOException | IllegalArgumentException | IllegalStateException e) {
            failure = e instanceof IOException io ? io : new IOException(e.getMessage(), e);
            synchronized (lock) {
                lock.notifyAll();
            }
        } catch (InterruptedException e) {
            failure = new InterruptedIOException("trace writer interrupted");
        }
    }

    private void awaitDrain() throws InterruptedIOException {
        try {
            lock.wait();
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
