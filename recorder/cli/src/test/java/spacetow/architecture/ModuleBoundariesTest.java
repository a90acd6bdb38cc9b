package spacetow.architecture;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.Architectures.layeredArchitecture;

import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.core.importer.Location;
import com.tngtech.archunit.junit.AnalyzeClasses;
import com.tngtech.archunit.junit.ArchTest;
import com.tngtech.archunit.lang.ArchRule;

/**
 * The module map of docs/architecture.md as rules over every main class of the project. Maven
 * already refuses an import of a module that is not a declared dependency; these rules also catch
 * what a dependency exposes transitively (the engine through the game, the MCAP library through
 * the traces) and the package-level boundaries inside modules.
 */
@AnalyzeClasses(packages = {"crappy", "spacetow"}, importOptions = ModuleBoundariesTest.MainCodeOnly.class)
class ModuleBoundariesTest {
    @ArchTest
    static final ArchRule modulesDependOnlyDownwards = layeredArchitecture().consideringOnlyDependenciesInLayers()
            .layer("engine").definedBy("crappy..")
            .layer("game").definedBy("spacetow.level..", "spacetow.game..", "spacetow.input..")
            .layer("files").definedBy("spacetow.files..")
            .layer("mcap").definedBy("spacetow.mcap")
            .layer("mcap-conformance").definedBy("spacetow.mcap.conformance..")
            .layer("trace").definedBy("spacetow.trace..", "spacetow.golden..")
            .layer("bench").definedBy("spacetow.bench..", "spacetow.fuzz..")
            .layer("desktop").definedBy("spacetow.desktop..")
            .layer("cli").definedBy("spacetow.cli..")
            .whereLayer("cli").mayNotBeAccessedByAnyLayer()
            .whereLayer("desktop").mayOnlyBeAccessedByLayers("cli")
            .whereLayer("bench").mayOnlyBeAccessedByLayers("cli")
            .whereLayer("mcap-conformance").mayOnlyBeAccessedByLayers("cli")
            .whereLayer("trace").mayOnlyBeAccessedByLayers("desktop", "cli")
            .whereLayer("files").mayOnlyBeAccessedByLayers("trace", "bench", "desktop", "cli")
            .whereLayer("mcap").mayOnlyBeAccessedByLayers("mcap-conformance", "trace", "bench", "desktop", "cli")
            .whereLayer("game").mayOnlyBeAccessedByLayers("trace", "bench", "desktop", "cli")
            .whereLayer("engine").mayOnlyBeAccessedByLayers("game", "trace", "bench", "desktop", "cli");

    @ArchTest
    static final ArchRule mcapNeedsOnlyTheJdkAndItsCodecs = classes().that().resideInAPackage("spacetow.mcap")
            .should().onlyDependOnClassesThat().resideInAnyPackage(
                    "java..", "spacetow.mcap..", "com.github.luben.zstd..", "net.jpountz..")
            .because("the MCAP library is usable alone: it knows nothing of traces, games or engines");

    @ArchTest
    static final ArchRule outputFilesNeedOnlyTheJdk = classes().that().resideInAPackage("spacetow.files..")
            .should().onlyDependOnClassesThat().resideInAnyPackage("java..", "spacetow.files..")
            .because("every writing command shares one small output-file facility that knows nothing of what it writes");

    @ArchTest
    static final ArchRule picocliOnlyInTheCli = noClasses().that().resideOutsideOfPackage("spacetow.cli..")
            .should().dependOnClassesThat().resideInAPackage("picocli..")
            .because("commands parse and map exit codes; the services they call do not know about the command line");

    @ArchTest
    static final ArchRule windowsOnlyInTheDesktop = noClasses().that().resideOutsideOfPackages("spacetow.desktop..", "spacetow.cli..")
            .should().dependOnClassesThat().resideInAnyPackage("javax.swing..", "javax.sound..")
            .because("the game window, the viewer and sound are the desktop module's");

    @ArchTest
    static final ArchRule onlyMainExits = noClasses().that().doNotHaveFullyQualifiedName("spacetow.cli.Main")
            .should().callMethod(System.class, "exit", int.class)
            .because("exit codes are mapped in one place");

    /** Main classes only, also when another module's tests arrive on the classpath as a test jar. */
    static final class MainCodeOnly implements ImportOption {
        @Override
        public boolean includes(Location location) {
            return !location.contains("/test-classes/") && !location.contains("-tests.jar");
        }
    }
}
