package spacetow.cli;

import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import picocli.CommandLine;

/**
 * One example per command, shown at the end of its help. Kept in one table so that a test can
 * parse every example against the command tree (an example that stops parsing fails the build)
 * and check that no command lacks one.
 */
final class CommandExamples {
    private static final Map<String, List<String>> EXAMPLES = table();

    private CommandExamples() {
    }

    private static Map<String, List<String>> table() {
        Map<String, List<String>> m = new TreeMap<>();
        m.put("spacetow", List.of("spacetow golden verify", "spacetow record --level 1 --input fixtures/inputs/level1-complete.txt -o l1.mcap"));
        m.put("spacetow record", List.of("spacetow record --level 1 --input fixtures/inputs/level1-complete.txt -o l1.mcap",
                "spacetow record --from-trace l1.mcap --at 700 --input fixtures/inputs/level1-crash.txt -o branch.mcap"));
        m.put("spacetow replay", List.of("spacetow replay l1.mcap --from 1200"));
        m.put("spacetow verify", List.of("spacetow verify golden/level1-complete.mcap golden/level2-complete.mcap"));
        m.put("spacetow info", List.of("spacetow info l1.mcap"));
        m.put("spacetow sim", List.of("spacetow sim fixtures/scenes/pendulum.json --updates 600 -o pendulum.mcap"));
        m.put("spacetow check", List.of("spacetow check fixtures/scenes/*.json"));
        m.put("spacetow tune", List.of("spacetow tune fixtures/scenes/tune-stack.json --updates 150"));
        m.put("spacetow diff", List.of("spacetow diff a.mcap b.mcap --tolerance position=1e-9 --plot err.png"));
        m.put("spacetow golden", List.of("spacetow golden verify --level 1"));
        m.put("spacetow golden verify", List.of("spacetow golden verify --only level1-crash"));
        m.put("spacetow golden update", List.of("spacetow golden update --only level1-crash"));
        m.put("spacetow golden pending", List.of("spacetow golden pending"));
        m.put("spacetow golden review", List.of("spacetow golden review level1-crash"));
        m.put("spacetow golden accept", List.of("spacetow golden accept level1-crash", "spacetow golden accept --all"));
        m.put("spacetow golden reject", List.of("spacetow golden reject level1-crash"));
        m.put("spacetow golden add", List.of("spacetow golden add level1-tow --level 1 --input fixtures/inputs/level1-complete.txt"));
        m.put("spacetow mcap", List.of("spacetow mcap doctor l1.mcap"));
        m.put("spacetow mcap info", List.of("spacetow mcap info l1.mcap"));
        m.put("spacetow mcap doctor", List.of("spacetow mcap doctor l1.mcap"));
        m.put("spacetow mcap cat", List.of("spacetow mcap cat l1.mcap --topics /events --json"));
        m.put("spacetow mcap recover", List.of("spacetow mcap recover l1.mcap.3f9a2c1d.partial l1-recovered.mcap"));
        m.put("spacetow mcap conformance", List.of("spacetow mcap conformance read file.mcap"));
        m.put("spacetow mcap conformance read", List.of("spacetow mcap conformance read file.mcap"));
        m.put("spacetow mcap conformance write", List.of("spacetow mcap conformance write variant.json -o variant.mcap"));
        m.put("spacetow mcap bench", List.of("spacetow mcap bench"));
        m.put("spacetow play", List.of("spacetow play --level 2 --record mine.mcap", "spacetow play --level-file my-cave.json"));
        m.put("spacetow view", List.of("spacetow view golden/level1-complete.mcap"));
        m.put("spacetow render", List.of("spacetow render golden/level1-complete.mcap --update 500 -o frame.png"));
        m.put("spacetow bench", List.of("spacetow bench scene cave pyramid rain"));
        m.put("spacetow bench accuracy", List.of("spacetow bench accuracy --quick --out-dir target/study"));
        m.put("spacetow bench scene", List.of("spacetow bench scene cave --sleep"));
        m.put("spacetow bench frontier", List.of("spacetow bench frontier pyramid --quick --out-dir target/frontier"));
        m.put("spacetow bench update", List.of("spacetow bench update --measured 1000"));
        m.put("spacetow bench extremes", List.of("spacetow bench extremes --only mass,speed"));
        m.put("spacetow bench long-play", List.of("spacetow bench long-play --minutes 10 --report-every 1"));
        m.put("spacetow bench fuzz", List.of("spacetow bench fuzz --target level --cases 10000"));
        m.put("spacetow bench record", List.of("spacetow bench record --runs 3"));
        m.put("spacetow trace", List.of("spacetow trace upgrade old.mcap new.mcap"));
        m.put("spacetow trace upgrade", List.of("spacetow trace upgrade old.mcap new.mcap"));
        m.put("spacetow completion", List.of("source <(spacetow completion bash)"));
        return m;
    }

    /** The examples of the command with this qualified name ({@code spacetow mcap cat}); empty if none. */
    static List<String> of(String qualifiedName) {
        return EXAMPLES.getOrDefault(qualifiedName, List.of());
    }

    /** Every command in the table. */
    static Map<String, List<String>> all() {
        return EXAMPLES;
    }

    /** Appends the command's examples to the end of its help. */
    static void addTo(CommandLine line) {
        List<String> examples = of(line.getCommandSpec().qualifiedName());
        if (examples.isEmpty()) {
            return;
        }
        List<String> footer = new java.util.ArrayList<>(List.of(line.getCommandSpec().usageMessage().footer()));
        footer.add("");
        footer.add(examples.size() == 1 ? "Example:" : "Examples:");
        for (String example : examples) {
            footer.add("  " + example);
        }
        line.getCommandSpec().usageMessage().footer(footer.toArray(String[]::new));
    }
}
