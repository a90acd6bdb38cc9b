package spacetow.cli.hostile;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import spacetow.cli.Main;
import spacetow.files.ExclusiveLock;
import spacetow.files.OutputFile;
import spacetow.golden.GoldenFixtures;
import spacetow.mcap.Chunk;
import spacetow.mcap.Compression;
import spacetow.mcap.HostileFiles;

/**
 * Generates the hostile files. The reading side: decompression bombs and a conflicting channel
 * grafted onto a real trace, golden manifests whose script escapes the repository, an input script
 * that declares too many updates, scenes too large or overflowing ({@link HostileCorpusTest} runs
 * every reader on them). The writing side ({@link HostileTarget}): outputs that are a FIFO, a
 * device node, a directory, a link to a sentinel file or to nothing, links to the sentinel planted
 * at every predictable temporary and lock name, and outputs another process holds
 * ({@link #hold}); {@link HostileWritersTest} runs every writing command against them. Nothing
 * here is committed: a bomb is kilobytes on disk but 2 GB once expanded, and special files cannot
 * be, so they are made where they are used.
 *
 * <p>Run by hand: {@code java -cp <test classpath> spacetow.cli.hostile.HostileCorpus DIR} writes
 * them all into DIR (the writing side under {@code DIR/writing/<target>/out.mcap}, to try any
 * command's output on); {@code ... HostileCorpus hold PATH...} holds each output PATH (a folder:
 * its {@code .lock}, as {@code golden/} and {@code --out-dir} are locked) until its standard input
 * closes, as a concurrent writer would.
 */
public final class HostileCorpus {
    /** What each bomb really expands to: far beyond any small heap. */
    static final long BOMB = 2_100_000_000L;
    /** The input script of the audit: 77 bytes declaring 50 000 001 updates. */
    static final String LONG_SCRIPT = "10000000 up\n".repeat(5) + "1 up\n" + "#".repeat(11) + "\n";

    private HostileCorpus() {
    }

    public static void main(String[] args) throws IOException, InterruptedException {
        if (args.length > 0 && args[0].equals("hold")) {
            hold(java.util.Arrays.asList(args).subList(1, args.length).stream().map(Path::of).toList());
            return;
        }
        write(Path.of(args[0]));
        writeTargets(Files.createDirectories(Path.of(args[0]).resolve("writing")), "out.mcap");
    }

    /**
     * Plants every {@link HostileTarget} for an output called {@code name}, each in a folder of its
     * own under {@code dir} named after it (a target this machine cannot make is left out).
     */
    static void writeTargets(Path dir, String name) throws IOException, InterruptedException {
        for (HostileTarget target : HostileTarget.values()) {
            target.plant(Files.createDirectories(dir.resolve(target.name().toLowerCase(java.util.Locale.ROOT))), name);
        }
    }

    /**
     * Holds every output of {@code outputs} as a command writing it does (a folder through its
     * {@code .lock}, as golden/ and --out-dir are held), prints {@code held} once all are, and lets
     * them go when standard input closes: the concurrent writer of the corpus, run in a process of
     * its own.
     */
    static void hold(List<Path> outputs) throws IOException {
        List<AutoCloseable> held = new java.util.ArrayList<>();
        for (Path output : outputs) {
            held.add(Files.isDirectory(output) ? ExclusiveLock.acquire(output.resolve(".lock"), output.toString())
                    : OutputFile.claim(output, true, List.of()));
        }
        System.out.println("held");
        System.out.flush();
        System.in.readAllBytes();
        for (AutoCloseable lock : held) {
            try {
                lock.close();
            } catch (Exception e) {
                throw new IOException("releasing " + lock, e);
            }
        }
    }

    /** Writes every hostile file into {@code dir} (which must exist). */
    static void write(Path dir) throws IOException {
        Path clean = dir.resolve("clean.mcap");
        record(clean);
        byte[] trace = Files.readAllBytes(clean);
        for (Compression compression : List.of(Compression.ZSTD, Compression.LZ4)) {
            Chunk bomb = HostileFiles.bombChunk(compression, BOMB, BOMB);
            String name = "bomb-" + compression.wireName();
            Files.write(dir.resolve(name + ".mcap"), HostileFiles.graft(trace, List.of(bomb)));
            Chunk lying = new Chunk(0, 0, 1 << 20, 0, bomb.compression(), bomb.records());
            Files.write(dir.resolve(name + "-lying.mcap"), HostileFiles.graft(trace, List.of(lying)));
        }
        Files.write(dir.resolve("conflicting-channel.mcap"),
                HostileFiles.graft(trace, List.of(HostileFiles.conflictingChannelFor(trace))));
        Files.writeString(dir.resolve("long-script.txt"), LONG_SCRIPT);
        writeScenes(dir);
        escapingRepo(dir.resolve("repo-absolute"), "/etc/passwd");
        escapingRepo(dir.resolve("repo-dotdot"), "../../../../../../../../etc/passwd");
        Path linked = escapingRepo(dir.resolve("repo-symlink"), "fixtures/inputs/outside.txt");
        Files.createSymbolicLink(linked.resolve("fixtures/inputs/outside.txt"), Path.of("/etc/passwd"));
    }

    /** A small, valid trace of the pendulum scene, for the grafts and for diff. */
    private static void record(Path out) {
        StringWriter err = new StringWriter();
        String scene = Path.of(System.getProperty("spacetow.repo.root", "..")).resolve("fixtures/scenes/pendulum.json")
                .toString();
        int code = Main.run(new PrintWriter(new StringWriter()), new PrintWriter(err), "sim", scene, "--updates", "60",
                "--keyframe-every", "20", "--out", out.toString());
        if (code != 0) {
            throw new IllegalStateException("recording the clean trace failed: " + err);
        }
    }

    /**
     * A million bodies (55 MB, six million values), six million values in a 12 MB file, nesting 71
     * deep, a 21-million-character name, a 61 MiB file, and a density whose mass overflows.
     */
    private static void writeScenes(Path dir) throws IOException {
        String head = "{\"format\":\"crappy-scene\",\"version\":1,\"name\":\"hostile\",\"world\":{\"gravity\":[0,-9.81],"
                + "\"deltaT\":0.02},\"bodies\":[";
        try (OutputStream out = Files.newOutputStream(dir.resolve("million-bodies.json"))) {
            out.write(head.getBytes(StandardCharsets.US_ASCII));
            byte[] body = "{\"type\":\"static\",\"shape\":{\"kind\":\"circle\",\"radius\":1}},"
                    .getBytes(StandardCharsets.US_ASCII);
            for (int i = 0; i < 999_999; i++) {
                out.write(body);
            }
            out.write("{\"type\":\"static\",\"shape\":{\"kind\":\"circle\",\"radius\":1}}]}".getBytes(StandardCharsets.US_ASCII));
        }
        Files.writeString(dir.resolve("million-values.json"), head + "{\"type\":\"static\",\"shape\":{\"kind\":\"polygon\","
                + "\"vertices\":[" + "[0,0],".repeat(2_000_000) + "[0,0]]}}]}");
        Files.writeString(dir.resolve("deep.json"), head.replace("\"bodies\":[", "\"description\":\"\",\"bodies\":")
                + "[".repeat(70) + "]".repeat(70) + "}");
        Files.writeString(dir.resolve("long-string.json"), "{\"format\":\"crappy-scene\",\"version\":1,\"name\":\""
                + "x".repeat(21_000_000) + "\"}");
        try (java.io.RandomAccessFile sparse = new java.io.RandomAccessFile(dir.resolve("oversized.json").toFile(), "rw")) {
            // 61 MiB of nothing on disk: refused by its size before a byte is read
            sparse.setLength(61L << 20);
        }
        Files.writeString(dir.resolve("density-1e308.json"), head + "{\"type\":\"dynamic\",\"shape\":{\"kind\":\"circle\","
                + "\"radius\":2},\"density\":1e308}]}");
    }

    /** A repository holding golden level1-crash, its manifest entry's script replaced by {@code script}. */
    private static Path escapingRepo(Path root, String script) throws IOException {
        GoldenFixtures.copy(root, "level1-crash");
        Path manifest = root.resolve("golden/manifest.json");
        ObjectMapper mapper = new ObjectMapper();
        ObjectNode node = (ObjectNode) mapper.readTree(manifest.toFile());
        ((ObjectNode) node.get("entries").get(0)).put("script", script);
        mapper.writerWithDefaultPrettyPrinter().writeValue(manifest.toFile(), node);
        return root;
    }
}
