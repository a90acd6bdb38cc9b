package spacetow.files;

import java.io.BufferedOutputStream;
import java.io.FilterOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.Collection;
import java.util.Collections;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

/**
 * One output of a command, claimed before the work starts and written safely:
 * <ul>
 * <li>{@link #claim} refuses, before anything is computed, an output whose folder is missing, that
 * is a directory, a device, a FIFO or a socket, that is the same file as an input (links and
 * {@code ./x} against {@code x} included), that exists when replacing it was not asked for, that
 * cannot be written, or that another process is writing; it then holds a lock on the output for
 * the whole run;</li>
 * <li>{@link #open} creates a temporary file beside the output under a unique name, with
 * {@code CREATE_NEW} and {@code NOFOLLOW_LINKS}, so nothing planted at that name (a symbolic link)
 * is ever written through;</li>
 * <li>{@link #commit} syncs it and renames it over the output in one atomic step; {@link #close}
 * without a commit removes it. The output is always either what it was or complete. A writer
 * that writes the stream on a thread of its own may {@link #sync} there once it is done, so the
 * commit only renames.</li>
 * </ul>
 * A write that fails is an {@link OutputWriteException} naming the output and the reason. The
 * standard output ({@code -}) can stand in for a file where a format allows it.
 */
public final class OutputFile implements AutoCloseable {
    /** The name that means standard output, where a command allows it. */
    public static final String STANDARD_OUTPUT = "-";

    /**
     * The outputs being written now, in the order they were opened, so that a process stopped by
     * a signal can say what it kept and discarded ({@link #abandonAll}); the shutdown hook that
     * asks runs on another thread, hence the synchronisation.
     */
    private static final Set<OutputFile> OPEN = Collections.synchronizedSet(new LinkedHashSet<>());

    private final Path target;
    private final Path destination;
    private final boolean replace;
    private final ExclusiveLock lock;
    private final OutputStream standardOutput;
    private Path partial;
    private FileChannel channel;
    private Tagged stream;
    /** The stream's byte count when {@link #sync} last synced it, or -1. */
    private long syncedBytes = -1;
    private boolean committed;
    private boolean keep;
    private boolean recoverable;
    private boolean closed;
    /** The {@link #scratch} files made for this output, removed when it is closed. */
    private final List<Path> scratches = new ArrayList<>();

    private OutputFile(Path target, Path destination, boolean replace, ExclusiveLock lock, OutputStream standardOutput) {
        this.target = target;
        this.destination = destination;
        this.replace = replace;
        this.lock = lock;
        this.standardOutput = standardOutput;
    }

    /** Whether {@code path} is the name {@code -}, standard output. */
    public static boolean isStandardOutput(Path path) {
        return path.toString().equals(STANDARD_OUTPUT);
    }

    /** Standard output as an output: nothing to lock, nothing to rename; {@link #open} returns {@code out}. */
    public static OutputFile standardOutput(OutputStream out) {
        return new OutputFile(Path.of(STANDARD_OUTPUT), null, true, null, out);
    }

    /**
     * Claims {@code target}, replacing an existing file only when {@code replace} is set and never
     * when it is one of {@code inputs}; see the class comment for what is refused.
     *
     * @throws OutputRefusedException naming the output and why it is refused
     */
    public static OutputFile claim(Path target, boolean replace, Collection<Path> inputs) throws IOException {
        Path destination = OutputChecks.destination(target);
        ExclusiveLock lock = ExclusiveLock.acquire(lockFile(destination), target.toString());
        try {
            OutputChecks.requireAllowed(target, destination, replace, inputs);
            return new OutputFile(target, destination, replace, lock, null);
        } catch (IOException | RuntimeException e) {
            lock.close();
            throw e;
        }
    }

    /**
     * Writes {@code text} (UTF-8) as the whole of {@code target}, replacing it: claimed, written to
     * a temporary file and renamed into place, so a failure (a full disk) leaves the target as it
     * was and is an {@link OutputWriteException} naming it.
     */
    public static void writeText(Path target, String text) throws IOException {
        try (OutputFile file = claim(target, true, List.of())) {
            try (OutputStream out = file.open()) {
                out.write(text.getBytes(java.nio.charset.StandardCharsets.UTF_8));
            }
            file.commit();
        }
    }

    /** The output as it was named (for messages). */
    public Path target() {
        return target;
    }

    public boolean isStandardOutput() {
        return standardOutput != null;
    }

    /**
     * The stream to write the output to: a new temporary file beside it (once per claim). Closing
     * the stream flushes it; only {@link #commit} puts the file in place. Every failure of the
     * stream is an {@link OutputWriteException} naming the output.
     */
    public OutputStream open() throws IOException {
        if (stream != null) {
            throw new IllegalStateException(target + " is already open");
        }
        if (isStandardOutput()) {
            stream = new Tagged(target, new BufferedOutputStream(new FilterOutputStream(standardOutput) {
                @Override
                public void close() throws IOException {
                    flush();
                }
            }, 1 << 16));
            return stream;
        }
        channel = createPartial();
        stream = new Tagged(target, new BufferedOutputStream(
                SimulatedFullDisk.limit(partial, Channels.newOutputStream(channel)), 1 << 16));
        OPEN.add(this);
        return stream;
    }

    /** The temporary file being written, or null before {@link #open} and for standard output. */
    public Path partial() {
        return partial;
    }

    /**
     * Flushes what has been written to the stream and syncs it to the disk, on the thread that
     * writes the stream (a writer thread that has just completed the file, so that the thread
     * that commits need not wait for the disk); a {@link #commit} with nothing written since only
     * renames. The committing thread must take the stream over from this one as it takes over the
     * writes (the writer thread joined). Standard output is only flushed.
     */
    public void sync() throws IOException {
        if (stream == null) {
            throw new IllegalStateException(target + " was never opened");
        }
        stream.flush();
        if (isStandardOutput()) {
            return;
        }
        try {
            channel.force(true);
        } catch (IOException e) {
            throw new OutputWriteException(target, e);
        }
        syncedBytes = stream.written;
    }

    /**
     * Syncs the written file to disk (unless {@link #sync} did and nothing was written since) and
     * renames it over the output.
     */
    public void commit() throws IOException {
        if (stream == null) {
            throw new IllegalStateException(target + " was never opened");
        }
        try {
            stream.flush();
            if (isStandardOutput()) {
                committed = true;
                return;
            }
            if (syncedBytes != stream.written) {
                channel.force(true);
            }
            channel.close();
        } catch (IOException e) {
            throw e instanceof OutputWriteException ? e : new OutputWriteException(target, e);
        }
        OutputChecks.requireStillReplaceable(target, destination, replace);
        try {
            Files.move(partial, destination, StandardCopyOption.ATOMIC_MOVE);
        } catch (IOException e) {
            throw new OutputWriteException(target, e);
        }
        committed = true;
        syncDirectory(destination.getParent());
    }

    /**
     * Keeps the temporary file when this output is closed without a commit (a recording that
     * failed part-way keeps what reached the disk, for recovery) and returns it.
     */
    public Path keepPartial() {
        keep = true;
        return partial;
    }

    /**
     * Marks what is written as worth keeping if the process is stopped before the commit: what
     * reached the disk can be recovered (a trace's complete chunks).
     */
    public void recoverable() {
        recoverable = true;
    }

    /**
     * For a process being stopped (Ctrl-C, a kill): removes the temporary files of every output
     * still open unless {@link #recoverable()}, and says for each what happened to it.
     */
    public static List<String> abandonAll() {
        List<String> said = new ArrayList<>();
        synchronized (OPEN) {
            for (OutputFile file : OPEN) {
                try {
                    file.deleteScratches();
                } catch (IOException e) {
                    said.add(file.target + ": a scratch file beside it could not be removed");
                }
                if (file.partial == null) {
                    said.add(file.target + " not written");
                } else if (file.recoverable) {
                    said.add(file.target + " not written; what was written so far is kept in " + file.partial);
                } else {
                    try {
                        Files.deleteIfExists(file.partial);
                        said.add(file.target + " not written");
                    } catch (IOException e) {
                        said.add(file.target + " not written; " + file.partial + " could not be removed");
                    }
                }
            }
            OPEN.clear();
        }
        return said;
    }

    /**
     * Removes the temporary file unless committed or kept, and releases the output. Only the first
     * call does anything: an output handed from one owner to another (a claim taken over by a
     * recording) may be closed by both, and a second release must never remove a lock file that
     * another process has made since.
     */
    @Override
    public void close() throws IOException {
        if (closed) {
            return;
        }
        closed = true;
        OPEN.remove(this);
        try {
            if (channel != null && channel.isOpen()) {
                channel.close();
            }
            if (!committed && !keep && partial != null) {
                Files.deleteIfExists(partial);
            }
            deleteScratches();
        } finally {
            if (lock != null) {
                lock.close();
            }
        }
    }

    private void deleteScratches() throws IOException {
        for (Path scratch : scratches) {
            Files.deleteIfExists(scratch);
        }
        scratches.clear();
    }

    /** {@code .NAME.lock} beside the output: hidden, and removed again when the run ends. */
    static Path lockFile(Path destination) {
        return destination.resolveSibling("." + destination.getFileName() + ".lock");
    }

    /** {@code NAME.<unique>.partial} beside the output, created new, never through a link. */
    private FileChannel createPartial() throws IOException {
        return createBeside("partial", StandardOpenOption.WRITE);
    }

    /**
     * A scratch file beside the output ({@code NAME.<unique>.KIND}), created new and never through
     * a link, open to read and write, for data a command needs while it writes the output but
     * must not hold in memory. It is removed when this output is closed, committed or not, and
     * when the process is stopped ({@link #abandonAll}).
     */
    public FileChannel scratch(String kind) throws IOException {
        if (isStandardOutput()) {
            throw new IllegalStateException("no scratch file beside standard output");
        }
        return createBeside(kind, StandardOpenOption.READ, StandardOpenOption.WRITE);
    }

    /** Creates {@code NAME.<unique>.SUFFIX} beside the output; records it as the partial or a scratch file. */
    private FileChannel createBeside(String suffix, StandardOpenOption... modes) throws IOException {
        NewSibling.Created created;
        try {
            created = NewSibling.create(destination, suffix, modes);
        } catch (IOException e) {
            throw new OutputWriteException(target, e);
        }
        if (suffix.equals("partial")) {
            partial = created.path();
        } else {
            scratches.add(created.path());
            OPEN.add(this);
        }
        return created.channel();
    }

    /** Makes the rename itself durable; a file system that cannot sync a directory is left as it is. */
    private static void syncDirectory(Path dir) {
        try (FileChannel d = FileChannel.open(dir, StandardOpenOption.READ)) {
            d.force(true);
        } catch (IOException e) {
            // Not every platform can open a directory; the file itself is already synced.
        }
    }

    /** Turns every failure of the stream into one naming the output, and counts the bytes written. */
    private static final class Tagged extends FilterOutputStream {
        private final Path file;
        private long written;

        Tagged(Path file, OutputStream out) {
            super(out);
            this.file = file;
        }

        @Override
        public void write(int b) throws IOException {
            try {
                out.write(b);
                written++;
            } catch (IOException e) {
                throw tag(e);
            }
        }

        @Override
        public void write(byte[] b, int off, int len) throws IOException {
            try {
                out.write(b, off, len);
                written += len;
            } catch (IOException e) {
                throw tag(e);
            }
        }

        @Override
        public void flush() throws IOException {
            try {
                out.flush();
            } catch (IOException e) {
                throw tag(e);
            }
        }

        @Override
        public void close() throws IOException {
            flush();
        }

        private IOException tag(IOException e) {
            return e instanceof OutputWriteException ? e : new OutputWriteException(file, e);
        }
    }
}
