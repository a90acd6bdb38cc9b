package spacetow.files;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ExclusiveLockTest {
    @TempDir
    Path dir;

    @Test
    void oneHolderAtATimeAndTheLockFileGoesWithTheLastOne() throws IOException {
        Path file = dir.resolve(".lock");
        try (ExclusiveLock held = ExclusiveLock.acquire(file, dir.toString())) {
            assertTrue(Files.readString(file).startsWith(ProcessHandle.current().pid() + " "));
            OutputRefusedException e = assertThrows(OutputRefusedException.class, () -> ExclusiveLock.acquire(file, dir.toString()));
            assertEquals(OutputRefusedException.Reason.IN_USE, e.reason());
        }
        assertFalse(Files.exists(file));
        try (ExclusiveLock again = ExclusiveLock.acquire(file, dir.toString())) {
            assertTrue(Files.exists(file));
        }
    }

    @Test
    void aLongerTokenLeftByAKilledRunIsReplacedByTheNewHoldersAlone() throws IOException {
        Path file = dir.resolve(".lock");
        Files.writeString(file, "4194304 0c8e4f0e-5d1c-4b0a-9a55-6d7e1f2a3b4c");
        try (ExclusiveLock held = ExclusiveLock.acquire(file, dir.toString())) {
            // Read as another process would (this one's descriptors of the file are the lock's own).
            assertTrue(Files.readString(file).matches(ProcessHandle.current().pid() + " [0-9a-f]{16}"),
                    Files.readString(file));
        }
        assertFalse(Files.exists(file));
    }

    @Test
    void aLockInAFolderThatCannotBeWrittenIsRefusedAsNotWritable() {
        OutputRefusedException e = assertThrows(OutputRefusedException.class,
                () -> ExclusiveLock.acquire(dir.resolve("missing").resolve(".lock"), dir.toString()));
        assertEquals(OutputRefusedException.Reason.NOT_WRITABLE, e.reason());
    }
}
