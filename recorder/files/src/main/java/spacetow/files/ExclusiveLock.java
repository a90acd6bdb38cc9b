package spacetow.files;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Arrays;
import java.util.HashSet;
import java.util.Set;

/**
 * An advisory lock that one process at a time holds through a lock file, for as long as a run
 * takes. The operating system releases it when the process dies, so a killed run never leaves a
 * lock that blocks the next one; the lock file is removed on release.
 *
 * <p>Removing the file on release means a second process may lock the old file just after it was
 * unlinked. So a new holder writes a token of its own into the file it locked and reads it back
 * through the path: only when the path still leads to that file is the lock held. Only holders
 * remove the file, so a token read back proves no one else holds it.
 *
 * <p>These are POSIX record locks underneath, which a process loses when it closes <em>any</em>
 * descriptor of the file. So the read-back channel stays open as long as the lock is held, and a
 * second claim from this same process is answered from {@link #HELD} without opening the file.
 */
public final class ExclusiveLock implements AutoCloseable {
    private static final int ATTEMPTS = 5;
    /** The lock files this process holds (absolute, normalised); only membership is ever asked. */
    private static final Set<Path> HELD = new HashSet<>();

    private final Path file;
    private final FileChannel channel;
    private final FileChannel readBack;
    private final FileLock lock;
    private boolean released;

    private ExclusiveLock(Path file, FileChannel channel, FileChannel readBack, FileLock lock) {
        this.file = file;
        this.channel = channel;
        this.readBack = readBack;
        this.lock = lock;
    }

    /**
     * Takes the lock of {@code file}, or refuses at once when another process (or another part of
     * this one) holds it; {@code guarded} names what the lock protects, for the message.
     */
    public static ExclusiveLock acquire(Path file, String guarded) throws IOException {
        Path key = file.toAbsolutePath().normalize();
        synchronized (HELD) {
            if (HELD.contains(key)) {
                throw inUse(guarded, " (pid " + ProcessHandle.current().pid() + ")");
            }
            ExclusiveLock lock = lock(key, guarded);
            HELD.add(key);
            return lock;
        }
    }

    private static ExclusiveLock lock(Path file, String guarded) throws IOException {
        String token = ProcessHandle.current().pid() + " " + RandomHex.digits(16);
        for (int attempt = 0; attempt < ATTEMPTS; attempt++) {
            FileChannel channel = open(file, guarded);
            FileLock lock = tryLock(channel);
            if (lock == null) {
                channel.close();
                throw inUse(guarded, holder(file));
            }
            byte[] written = writeToken(file, guarded, channel, lock, token);
            FileChannel readBack = openExisting(file);
            if (readBack != null && readsBack(readBack, written, channel)) {
                return new ExclusiveLock(file, channel, readBack, lock);
            }
            // The file was removed by the holder that just released it: lock the one now at the path.
            if (readBack != null) {
                readBack.close();
            }
            lock.release();
            channel.close();
        }
        throw inUse(guarded, "");
    }

    /**
     * Writes this holder's token over the start of the locked file (what is left after it, of a
     * longer token of a killed run, is cut off once the token has been read back) and returns its
     * bytes. When that fails (a full disk), the lock is let go and the file removed if it is still
     * empty, which every holder's file is not: a failed run leaves no lock file behind and never
     * removes another holder's.
     */
    private static byte[] writeToken(Path file, String guarded, FileChannel channel, FileLock lock, String token)
            throws IOException {
        byte[] bytes = token.getBytes(StandardCharsets.UTF_8);
        try {
            channel.write(ByteBuffer.wrap(bytes), 0);
            return bytes;
        } catch (IOException e) {
            try {
                if (Files.size(file) == 0) {
                    Files.deleteIfExists(file);
                }
            } catch (IOException gone) {
                // Already removed: nothing is left behind.
            } finally {
                lock.release();
                channel.close();
            }
            throw new OutputWriteException(Path.of(guarded), e);
        }
    }

    private static FileChannel open(Path file, String guarded) throws IOException {
        try {
            return FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.READ, StandardOpenOption.WRITE,
                    LinkOption.NOFOLLOW_LINKS);
        } catch (IOException e) {
            if (Files.isSymbolicLink(file)) {
                // Planted where the lock goes: following it would write the token into whatever it leads
                // to (the JDK reports the refused link as a plain IOException).
                throw new OutputRefusedException(Path.of(guarded), OutputRefusedException.Reason.NOT_WRITABLE,
                        guarded + ": its lock file " + file + " is a symbolic link; refusing to follow it");
            }
            if (!(e instanceof java.nio.file.FileSystemException)) {
                throw e;
            }
            throw new OutputRefusedException(Path.of(guarded), OutputRefusedException.Reason.NOT_WRITABLE,
                    guarded + ": cannot write in " + parentOf(file) + ": " + OutputWriteException.reason(e));
        }
    }

    private static FileChannel openExisting(Path file) throws IOException {
        try {
            return FileChannel.open(file, StandardOpenOption.READ, LinkOption.NOFOLLOW_LINKS);
        } catch (NoSuchFileException e) {
            return null;
        }
    }

    /**
     * Whether the file at the path starts with the token just written through {@code locked}:
     * then the path leads to the locked file (the token is this holder's alone). A longer
     * content is a killed run's token under this one, cut off here so the file holds the token alone.
     */
    private static boolean readsBack(FileChannel readBack, byte[] token, FileChannel locked) throws IOException {
        ByteBuffer buffer = ByteBuffer.allocate(256);
        readBack.read(buffer, 0);
        if (buffer.position() < token.length
                || !Arrays.equals(buffer.array(), 0, token.length, token, 0, token.length)) {
            return false;
        }
        if (buffer.position() > token.length) {
            locked.truncate(token.length);
        }
        return true;
    }

    private static FileLock tryLock(FileChannel channel) throws IOException {
        try {
            return channel.tryLock();
        } catch (OverlappingFileLockException e) {
            return null;
        }
    }

    private static OutputRefusedException inUse(String guarded, String holder) {
        return new OutputRefusedException(Path.of(guarded), OutputRefusedException.Reason.IN_USE, guarded
                + " is in use by another process" + holder + "; try again when it has finished");
    }

    /**
     * " (pid N)" from the lock file's token, or nothing when it cannot be read. Reading opens and
     * closes the file, which is harmless here: this process holds no lock on it.
     */
    private static String holder(Path file) {
        try {
            String token = Files.readString(file, StandardCharsets.UTF_8);
            int space = token.indexOf(' ');
            return space > 0 ? " (pid " + token.substring(0, space) + ")" : "";
        } catch (IOException e) {
            return "";
        }
    }

    private static Path parentOf(Path file) {
        Path parent = file.toAbsolutePath().getParent();
        return parent == null ? file : parent;
    }

    /**
     * Removes the lock file, then releases the lock (in that order: see the class comment). Only
     * the first call does anything: once released, the file at the path may be another holder's.
     */
    @Override
    public void close() throws IOException {
        synchronized (HELD) {
            if (released) {
                return;
            }
            released = true;
            try {
                Files.deleteIfExists(file);
            } finally {
                try {
                    lock.release();
                } finally {
                    channel.close();
                    readBack.close();
                    HELD.remove(file);
                }
            }
        }
    }
}
