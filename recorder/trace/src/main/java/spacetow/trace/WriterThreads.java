package spacetow.trace;

import java.util.concurrent.Executor;
import java.util.concurrent.SynchronousQueue;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;

/**
 * The threads trace writers write their files on ({@link BackgroundMcapWriter}): daemon threads
 * named {@code trace-writer}, one per file being written, each kept for a minute after its file is
 * done. A process that records again meanwhile (the desktop, one recording after another;
 * {@code bench record}) hands the next file to a waiting thread instead of starting one, which
 * would cost its simulating thread about as much as a short recording's whole setup. The first
 * recording of a process starts its thread. Nothing queues: a file handed over while every thread
 * is busy gets a new thread, so recordings never wait for each other.
 */
final class WriterThreads {
    private static final long KEEP_SECONDS = 60;
    private static final ThreadPoolExecutor THREADS = new ThreadPoolExecutor(0, Integer.MAX_VALUE, KEEP_SECONDS,
            TimeUnit.SECONDS, new SynchronousQueue<>(), task -> {
                Thread thread = new Thread(task, "trace-writer");
                thread.setDaemon(true);
                return thread;
            });

    private WriterThreads() {
    }

    static Executor executor() {
        return THREADS;
    }
}
