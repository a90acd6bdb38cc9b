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
    void aLockInAFolderThatCannotBeWrittenIsRefusedAsNotWritable() {
        OutputRefusedException e = assertThrows(OutputRefusedException.class,
                () -> ExclusiveLock.acquire(dir.resolve("missing").resolve(".lock"), dir.toString()));
        assertEquals(OutputRefusedException.Reason.NOT_WRITABLE, e.reason());
    }
}
