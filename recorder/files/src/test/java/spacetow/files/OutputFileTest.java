package spacetow.files;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.files.OutputRefusedException.Reason;

class OutputFileTest {
    @TempDir
    Path dir;

    private static void write(OutputFile file, String text) throws IOException {
        try (OutputStream out = file.open()) {
            out.write(text.getBytes(StandardCharsets.UTF_8));
        }
        file.commit();
    }

    private Reason refusal(Path target, boolean replace, Path... inputs) {
        return assertThrows(OutputRefusedException.class, () -> OutputFile.claim(target, replace, List.of(inputs)))
                .reason();
    }

    private List<String> names() throws IOException {
        try (Stream<Path> files = Files.list(dir)) {
            return files.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    @Test
    void aCommittedOutputIsInPlaceAndNothingElseIsLeft() throws IOException {
        Path out = dir.resolve("out.txt");
        try (OutputFile file = OutputFile.claim(out, false, List.of())) {
            write(file, "complete");
        }
        assertEquals("complete", Files.readString(out));
        assertEquals(List.of("out.txt"), names(), "no temporary or lock file is left");
    }

    @Test
    void writeTextReplacesTheWholeFileAndLeavesNothingElse() throws IOException {
        Path out = Files.writeString(dir.resolve("manifest.json"), "old and longer");
        OutputFile.writeText(out, "new \u00e9");
        assertEquals("new \u00e9", Files.readString(out, StandardCharsets.UTF_8));
        assertEquals(List.of("manifest.json"), names(), "no temporary or lock file is left");
    }

    @Test
    void anOutputClosedWithoutCommitLeavesTheOldFileAndNoTemporary() throws IOException {
        Path out = Files.writeString(dir.resolve("out.txt"), "old");
        try (OutputFile file = OutputFile.claim(out, true, List.of()); OutputStream s = file.open()) {
            s.write("half".getBytes(StandardCharsets.UTF_8));
            assertTrue(Files.exists(file.partial()));
        }
        assertEquals("old", Files.readString(out));
        assertEquals(List.of("out.txt"), names());
    }

    @Test
    void aScratchFileIsNewBesideTheOutputAndRemovedWhenItIsClosedCommittedOrNot() throws IOException {
        Path out = dir.resolve("out.txt");
        for (boolean commit : new boolean[] {true, false}) {
            try (OutputFile file = OutputFile.claim(out, true, List.of()); FileChannel scratch = file.scratch("hashes")) {
                scratch.write(ByteBuffer.wrap(new byte[] {1, 2, 3}));
                assertTrue(names().stream().anyMatch(n -> n.startsWith("out.txt.") && n.endsWith(".hashes")), names().toString());
                if (commit) {
                    write(file, "done");
                }
            }
            assertEquals(List.of("out.txt"), names(), "commit " + commit);
        }
    }

    @Test
    void anExistingOutputIsReplacedOnlyWhenAsked() throws IOException {
        Path out = Files.writeString(dir.resolve("out.txt"), "old");
        assertEquals(Reason.EXISTS, refusal(out, false));
        try (OutputFile file = OutputFile.claim(out, true, List.of())) {
            write(file, "new");
        }
        assertEquals("new", Files.readString(out));
    }

    @Test
    void anInputIsNeverAnOutputWhateverItsName() throws IOException {
        Path input = Files.writeString(dir.resolve("in.txt"), "input");
        Path link = Files.createSymbolicLink(dir.resolve("link.txt"), input);
        Path dotted = dir.resolve(".").resolve("in.txt");
        for (Path name : List.of(input, link, dotted)) {
            assertEquals(Reason.SAME_AS_INPUT, refusal(name, true, input), name.toString());
        }
        Path hard = Files.createLink(dir.resolve("hard.txt"), input);
        assertEquals(Reason.SAME_AS_INPUT, refusal(hard, true, input));
        assertEquals("input", Files.readString(input));
    }

    @Test
    void aLinkedOutputIsWrittenWhereTheLinkLeadsAndStaysALink() throws IOException {
        Path real = Files.writeString(dir.resolve("real.txt"), "old");
        Path link = Files.createSymbolicLink(dir.resolve("link.txt"), real);
        try (OutputFile file = OutputFile.claim(link, true, List.of())) {
            write(file, "new");
        }
        assertTrue(Files.isSymbolicLink(link));
        assertEquals("new", Files.readString(real));
    }

    @Test
    void specialFilesAndDirectoriesAreNeverReplaced() throws IOException {
        Path devNull = Path.of("/dev/null");
        assumeTrue(Files.exists(devNull));
        assertEquals(Reason.NOT_REGULAR_FILE, refusal(devNull, true));
        assertEquals(Reason.NOT_REGULAR_FILE, refusal(Files.createSymbolicLink(dir.resolve("null"), devNull), true));
        assertEquals(Reason.NOT_REGULAR_FILE, refusal(
                Files.createSymbolicLink(dir.resolve("dangling"), dir.resolve("missing")), true));
        assertEquals(Reason.IS_DIRECTORY, refusal(Files.createDirectory(dir.resolve("sub")), true));
        assertTrue(Files.exists(devNull) && !Files.isRegularFile(devNull), "/dev/null is still a device");
    }

    @Test
    void aMissingFolderIsRefusedBeforeAnythingIsCreated() throws IOException {
        OutputRefusedException e = assertThrows(OutputRefusedException.class,
                () -> OutputFile.claim(dir.resolve("nowhere").resolve("out.txt"), true, List.of()));
        assertEquals(Reason.NO_DIRECTORY, e.reason());
        assertEquals(dir.resolve("nowhere").resolve("out.txt") + ": directory " + dir.resolve("nowhere")
                + " does not exist", e.getMessage());
        assertEquals(List.of(), names());
    }

    @Test
    void aSecondWriterOfTheSameOutputIsRefusedWhileTheFirstRuns() throws IOException {
        Path out = dir.resolve("out.txt");
        try (OutputFile first = OutputFile.claim(out, true, List.of())) {
            OutputRefusedException e = assertThrows(OutputRefusedException.class,
                    () -> OutputFile.claim(dir.resolve(".").resolve("out.txt"), true, List.of()));
            assertEquals(Reason.IN_USE, e.reason());
            assertTrue(e.getMessage().contains("is in use by another process (pid "
                    + ProcessHandle.current().pid() + ")"), e.getMessage());
            write(first, "first");
        }
        try (OutputFile second = OutputFile.claim(out, true, List.of())) {
            write(second, "second");
        }
        assertEquals("second", Files.readString(out));
    }

    @Test
    void aLockFileLeftByAKilledRunDoesNotBlock() throws IOException {
        Path out = dir.resolve("out.txt");
        Files.writeString(OutputFile.lockFile(out), "12345 left-over");
        try (OutputFile file = OutputFile.claim(out, false, List.of())) {
            write(file, "done");
        }
        assertEquals(List.of("out.txt"), names());
    }

    @Test
    void aPlantedLinkAtATemporaryNameIsNeverWrittenThrough() throws IOException {
        Path victim = Files.writeString(dir.resolve("victim.txt"), "precious");
        Path out = dir.resolve("out.txt");
        Files.createSymbolicLink(dir.resolve("out.txt.partial"), victim);
        try (OutputFile file = OutputFile.claim(out, false, List.of())) {
            write(file, "output");
        }
        assertEquals("precious", Files.readString(victim));
        assertEquals("output", Files.readString(out));
        assertFalse(Files.isSymbolicLink(out));
        assertTrue(Files.isSymbolicLink(dir.resolve("out.txt.partial")), "left as it was");
    }

    @Test
    void aTemporaryFileIsCreatedNewAndNotThroughALink() throws IOException {
        Path out = dir.resolve("out.txt");
        try (OutputFile file = OutputFile.claim(out, false, List.of()); OutputStream s = file.open()) {
            Path partial = file.partial();
            assertTrue(partial.getFileName().toString().matches("out\\.txt\\.[0-9a-f]{8}\\.partial"), partial.toString());
            assertTrue(Files.isRegularFile(partial, LinkOption.NOFOLLOW_LINKS));
        }
    }

    @Test
    void aFailedWriteNamesTheOutputAndTheReason() {
        OutputStream full = new OutputStream() {
            @Override
            public void write(int b) throws IOException {
                throw new IOException("No space left on device");
            }
        };
        OutputFile file = OutputFile.standardOutput(full);
        OutputWriteException e = assertThrows(OutputWriteException.class, () -> write(file, "x".repeat(1 << 17)));
        assertEquals("-: cannot write: No space left on device", e.getMessage());
    }

    @Test
    void aReadOnlyOutputIsNotReplaced() throws IOException {
        Path out = Files.writeString(dir.resolve("out.txt"), "keep");
        assumeTrue(out.toFile().setWritable(false, false) && !Files.isWritable(out), "running as root");
        assertEquals(Reason.NOT_WRITABLE, refusal(out, true));
    }
}
