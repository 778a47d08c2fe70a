<?xml version="1.0"?>
<opencv_storage>
<cascade type_id="opencv-cascade-classifier">
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>20</height>
  <width>20</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.995</minHitRate>
    <maxFalseAlarm>0.5</maxFalseAlarm>
    <weightTrimRate>0.95</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount>
  </stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>BASIC</mode>
  </featureParams>
  <stageNum>16</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.4892582893371582</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 194 -0.0803728699684143</internalNodes>
          <leafValues>0.7438582181930542 -0.6439499258995056</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 57 -0.18146872520446777</internalNodes>
          <leafValues>0.6561762690544128 -0.4900873005390167</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 436 0.00476672500371933</internalNodes>
          <leafValues>-0.39850476384162903 0.44579797983169556</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 292 -0.0068720243871212006</internalNodes>
          <leafValues>0.6642975211143494 -0.20552149415016174</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 423 0.002835392951965332</internalNodes>
          <leafValues>-0.20371295511722565 0.7431641817092896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 424 0.0020533446222543716</internalNodes>
          <leafValues>-0.1991037279367447 0.5747615694999695</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 125 -0.0077088698744773865</internalNodes>
          <leafValues>0.5381955504417419 -0.21819710731506348</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.4214869737625122</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 298 0.07380412518978119</internalNodes>
          <leafValues>-0.4180024564266205 0.6955198049545288</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 144 0.017626985907554626</internalNodes>
          <leafValues>-0.41089844703674316 0.4759419858455658</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 13 -0.018014252185821533</internalNodes>
          <leafValues>0.518244743347168 -0.27445220947265625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 466 -0.006384134292602539</internalNodes>
          <leafValues>0.563865602016449 -0.20585091412067413</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 411 -0.0026668328791856766</internalNodes>
          <leafValues>0.5452434420585632 -0.24142837524414062</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 335 -0.004522610455751419</internalNodes>
          <leafValues>0.6113044619560242 -0.1743619441986084</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 36 -0.09082052111625671</internalNodes>
          <leafValues>0.6183422803878784 -0.11848340928554535</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 335 0.002575185149908066</internalNodes>
          <leafValues>-0.16104882955551147 0.5202880501747131</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 482 -0.0035614408552646637</internalNodes>
          <leafValues>0.4683869183063507 -0.16496793925762177</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 520 -0.0059449560940265656</internalNodes>
          <leafValues>0.3773210346698761 -0.21036410331726074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 405 0.002325650304555893</internalNodes>
          <leafValues>-0.2960916757583618 0.2796713709831238</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 367 -0.004058200865983963</internalNodes>
          <leafValues>0.5436016917228699 -0.13805603981018066</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 372 0.0015628784894943237</internalNodes>
          <leafValues>-0.14887139201164246 0.392147034406662</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 261 0.023419760167598724</internalNodes>
          <leafValues>0.07338209450244904 -0.8436488509178162</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>21</maxWeakCount>
      <stageThreshold>-1.237114429473877</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 57 -0.2822171449661255</internalNodes>
          <leafValues>0.7205452919006348 -0.2994108200073242</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 98 -0.1516750454902649</internalNodes>
          <leafValues>0.47892147302627563 -0.3622448146343231</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 81 -0.028064988553524017</internalNodes>
          <leafValues>0.40982306003570557 -0.18990549445152283</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 496 0.007262825965881348</internalNodes>
          <leafValues>-0.17738229036331177 0.4562804102897644</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 499 -0.0056818388402462006</internalNodes>
          <leafValues>0.547824501991272 -0.2008018046617508</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 431 -0.003667578101158142</internalNodes>
          <leafValues>0.5080608129501343 -0.1562243103981018</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 431 0.006166677922010422</internalNodes>
          <leafValues>-0.13028208911418915 0.7091009616851807</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 346 0.0044538527727127075</internalNodes>
          <leafValues>-0.2354806810617447 0.3125826418399811</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 539 0.015914764255285263</internalNodes>
          <leafValues>-0.17665883898735046 0.3544807434082031</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 178 -0.00575624406337738</internalNodes>
          <leafValues>0.5075741410255432 -0.12040920555591583</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 -0.0025229714810848236</internalNodes>
          <leafValues>0.41332337260246277 -0.16058751940727234</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 478 -0.0022528991103172302</internalNodes>
          <leafValues>0.4984187185764313 -0.1202421486377716</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 126 -0.023528143763542175</internalNodes>
          <leafValues>0.37247395515441895 -0.1698102205991745</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 478 0.0017204191535711288</internalNodes>
          <leafValues>-0.1437329649925232 0.45646417140960693</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 525 0.0037796273827552795</internalNodes>
          <leafValues>-0.2564779818058014 0.23693762719631195</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 120 -0.021998107433319092</internalNodes>
          <leafValues>0.5954457521438599 -0.10348392277956009</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 522 -0.0013368120416998863</internalNodes>
          <leafValues>0.4932892322540283 -0.10753270238637924</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 214 0.029512226581573486</internalNodes>
          <leafValues>0.08174395561218262 -0.745512068271637</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 180 0.004456028342247009</internalNodes>
          <leafValues>-0.15415912866592407 0.38502708077430725</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 212 0.015081152319908142</internalNodes>
          <leafValues>0.0932220071554184 -0.7010630369186401</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 165 -0.09074871242046356</internalNodes>
          <leafValues>-0.657150149345398 0.07226640731096268</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>22</maxWeakCount>
      <stageThreshold>-1.114408254623413</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 27 -0.2658204138278961</internalNodes>
          <leafValues>0.6844305396080017 -0.19382162392139435</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 354 0.014605917036533356</internalNodes>
          <leafValues>-0.1948734074831009 0.5024505853652954</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 130 -0.007195618003606796</internalNodes>
          <leafValues>0.5653267502784729 -0.14326819777488708</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 177 -0.001957104541361332</internalNodes>
          <leafValues>0.551738440990448 -0.21532797813415527</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 526 0.026943549513816833</internalNodes>
          <leafValues>-0.24117109179496765 0.34817367792129517</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 364 -0.004617895931005478</internalNodes>
          <leafValues>0.7662884593009949 -0.13203878700733185</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 364 0.0019277259707450867</internalNodes>
          <leafValues>-0.15937556326389313 0.5040090680122375</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 294 0.007884614169597626</internalNodes>
          <leafValues>-0.38967397809028625 0.22303396463394165</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 340 0.001539117656648159</internalNodes>
          <leafValues>-0.15472106635570526 0.5189013481140137</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 392 0.0854918360710144</internalNodes>
          <leafValues>0.14753293991088867 -0.6227993369102478</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 -0.0030691958963871002</internalNodes>
          <leafValues>0.43872883915901184 -0.15652786195278168</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 123 0.02563588321208954</internalNodes>
          <leafValues>-0.11429262161254883 0.43361473083496094</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 124 -0.02332790195941925</internalNodes>
          <leafValues>0.4819886088371277 -0.14034169912338257</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 330 0.0014679450541734695</internalNodes>
          <leafValues>-0.14055298268795013 0.38479405641555786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 454 0.059092819690704346</internalNodes>
          <leafValues>-0.25856348872184753 0.19378003478050232</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 330 -0.005165211856365204</internalNodes>
          <leafValues>0.6546212434768677 -0.1052112728357315</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 189 0.1807050108909607</internalNodes>
          <leafValues>-0.12201225012540817 0.3845241367816925</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 540 -0.0032796524465084076</internalNodes>
          <leafValues>0.44937142729759216 -0.12935562431812286</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 331 -0.010513905435800552</internalNodes>
          <leafValues>-0.5989692211151123 0.09134908020496368</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 149 0.004350900650024414</internalNodes>
          <leafValues>-0.1312374472618103 0.40792474150657654</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 281 -0.12115490436553955</internalNodes>
          <leafValues>-0.649081826210022 0.0884116068482399</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 255 0.02155342698097229</internalNodes>
          <leafValues>0.06770618259906769 -0.6847547292709351</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>27</maxWeakCount>
      <stageThreshold>-1.1582790613174438</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 2 -0.054792240262031555</internalNodes>
          <leafValues>0.6310493350028992 -0.21592147648334503</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 467 0.07800281047821045</internalNodes>
          <leafValues>-0.26090243458747864 0.4502513110637665</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 241 0.013207070529460907</internalNodes>
          <leafValues>-0.434593141078949 0.2431720644235611</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 481 -0.003860713914036751</internalNodes>
          <leafValues>0.4841917157173157 -0.1555393487215042</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 58 -0.016743507236242294</internalNodes>
          <leafValues>0.31810641288757324 -0.25970494747161865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 426 0.006788168102502823</internalNodes>
          <leafValues>-0.13574948906898499 0.6303054094314575</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 200 -0.025848329067230225</internalNodes>
          <leafValues>0.13661637902259827 -0.4645897448062897</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 357 0.006945356726646423</internalNodes>
          <leafValues>-0.129742830991745 0.4877919852733612</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 361 -0.002797359600663185</internalNodes>
          <leafValues>0.6053118705749512 -0.12014546990394592</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 349 -0.03372751176357269</internalNodes>
          <leafValues>0.24525491893291473 -0.21117611229419708</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 336 0.004676762968301773</internalNodes>
          <leafValues>-0.12331914901733398 0.5075571537017822</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 529 0.0032439567148685455</internalNodes>
          <leafValues>-0.08911846578121185 0.6047742962837219</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 175 0.022799506783485413</internalNodes>
          <leafValues>0.08276387304067612 -0.6095549464225769</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 0.028813309967517853</internalNodes>
          <leafValues>0.04792589694261551 -0.7399755120277405</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 556 0.02206134796142578</internalNodes>
          <leafValues>0.09557697176933289 -0.3981754183769226</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 51 0.022831693291664124</internalNodes>
          <leafValues>-0.09125245362520218 0.4893578290939331</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 437 0.0008009672164916992</internalNodes>
          <leafValues>-0.2362910956144333 0.18400561809539795</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 270 -0.10456956923007965</internalNodes>
          <leafValues>0.33207443356513977 -0.15308275818824768</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 235 -0.007663838565349579</internalNodes>
          <leafValues>0.3406244218349457 -0.14378006756305695</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 15 0.0031257588416337967</internalNodes>
          <leafValues>0.08977413922548294 -0.5073578953742981</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 480 -0.0011919829994440079</internalNodes>
          <leafValues>0.3292718529701233 -0.14885416626930237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 101 -0.18079474568367004</internalNodes>
          <leafValues>0.27539387345314026 -0.17436838150024414</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 319 -0.11600883305072784</internalNodes>
          <leafValues>-0.6807469129562378 0.06193102151155472</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 379 0.0018405523151159286</internalNodes>
          <leafValues>-0.14100974798202515 0.3224579095840454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 494 0.012957550585269928</internalNodes>
          <leafValues>0.07732629776000977 -0.5410487651824951</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 491 -0.0052972640842199326</internalNodes>
          <leafValues>0.5393204092979431 -0.08341275900602341</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 448 0.009951017796993256</internalNodes>
          <leafValues>-0.12415701895952225 0.31425952911376953</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>34</maxWeakCount>
      <stageThreshold>-1.124807357788086</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 21 -0.13205471634864807</internalNodes>
          <leafValues>0.603553056716919 -0.20763187110424042</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 118 -0.13401424884796143</internalNodes>
          <leafValues>0.42913535237312317 -0.26031556725502014</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 0.005671758204698563</internalNodes>
          <leafValues>-0.11036772280931473 0.6053493618965149</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 -0.003144489601254463</internalNodes>
          <leafValues>0.43715760111808777 -0.1950727254152298</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 524 0.03354020416736603</internalNodes>
          <leafValues>-0.18060311675071716 0.39703381061553955</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 485 -0.002312055788934231</internalNodes>
          <leafValues>0.48921263217926025 -0.1429743468761444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 429 0.0019045062363147736</internalNodes>
          <leafValues>-0.13923607766628265 0.41366055607795715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 257 -0.04164239764213562</internalNodes>
          <leafValues>0.15487967431545258 -0.37739989161491394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 410 -0.0107120331376791</internalNodes>
          <leafValues>0.5728086829185486 -0.08925239741802216</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 545 0.015526145696640015</internalNodes>
          <leafValues>-0.2727671265602112 0.1908276528120041</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 362 -0.006027605384588242</internalNodes>
          <leafValues>0.5657846331596375 -0.10128335654735565</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 0.07308413088321686</internalNodes>
          <leafValues>0.0920354574918747 -0.6806270480155945</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 256 -0.02776234596967697</internalNodes>
          <leafValues>-0.5798963904380798 0.08767124265432358</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 322 -0.009720288217067719</internalNodes>
          <leafValues>0.5927988886833191 -0.09654872864484787</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 384 0.001328304409980774</internalNodes>
          <leafValues>-0.3126623332500458 0.17094609141349792</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 33 0.03220607340335846</internalNodes>
          <leafValues>-0.13851115107536316 0.3854011595249176</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 574 -0.0045507438480854034</internalNodes>
          <leafValues>-0.44739845395088196 0.11526301503181458</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 575 0.0019614659249782562</internalNodes>
          <leafValues>0.1469792276620865 -0.39288270473480225</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 203 0.03379280865192413</internalNodes>
          <leafValues>0.05683278292417526 -0.7322711944580078</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 356 -0.0053165387362241745</internalNodes>
          <leafValues>0.5126420259475708 -0.0945468544960022</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 262 -0.025114484131336212</internalNodes>
          <leafValues>-0.7255717515945435 0.07062684744596481</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 514 0.003351818770170212</internalNodes>
          <leafValues>-0.14168770611286163 0.2841997444629669</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 513 -0.004636742174625397</internalNodes>
          <leafValues>0.4151921272277832 -0.130512073636055</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 1 -0.01357966661453247</internalNodes>
          <leafValues>-0.3301738500595093 0.11429859697818756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 452 0.007933378219604492</internalNodes>
          <leafValues>-0.09907861799001694 0.3718875050544739</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 20 0.08132997155189514</internalNodes>
          <leafValues>-0.06329251080751419 0.5788496136665344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 11 -0.09393411874771118</internalNodes>
          <leafValues>0.2795924246311188 -0.14206069707870483</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 269 0.022211812436580658</internalNodes>
          <leafValues>0.07162053883075714 -0.5940205454826355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 573 -0.0115819051861763</internalNodes>
          <leafValues>-0.3747653365135193 0.08746694773435593</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 453 0.0048955269157886505</internalNodes>
          <leafValues>-0.12295854836702347 0.31970536708831787</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 253 0.02631831169128418</internalNodes>
          <leafValues>0.08443240821361542 -0.47735121846199036</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 479 -0.0038840919733047485</internalNodes>
          <leafValues>0.29917630553245544 -0.13968974351882935</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 373 -0.004672683775424957</internalNodes>
          <leafValues>0.38353589177131653 -0.13025051355361938</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 337 0.0031217001378536224</internalNodes>
          <leafValues>-0.11897877603769302 0.35147300362586975</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>35</maxWeakCount>
      <stageThreshold>-1.053043007850647</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 188 -0.13869193196296692</internalNodes>
          <leafValues>0.5896487832069397 -0.20204894244670868</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 60 -0.4314610958099365</internalNodes>
          <leafValues>0.6390019059181213 -0.13472715020179749</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 329 -0.0022441931068897247</internalNodes>
          <leafValues>0.5019838213920593 -0.10917571932077408</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 232 0.005142994225025177</internalNodes>
          <leafValues>-0.12921684980392456 0.5239490866661072</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 473 0.01682087406516075</internalNodes>
          <leafValues>-0.31737327575683594 0.20715266466140747</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 225 -0.00646577775478363</internalNodes>
          <leafValues>0.1450130045413971 -0.3555591106414795</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 56 -0.11608491837978363</internalNodes>
          <leafValues>0.4809718132019043 -0.10355846583843231</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 265 -0.005131471902132034</internalNodes>
          <leafValues>0.4485899806022644 -0.12494510412216187</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 271 0.0020618420094251633</internalNodes>
          <leafValues>-0.11444917321205139 0.42243945598602295</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 328 -0.008775930851697922</internalNodes>
          <leafValues>-0.4956161081790924 0.10591481626033783</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 530 -0.003018077462911606</internalNodes>
          <leafValues>0.3794173002243042 -0.11360964179039001</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 368 0.007401823997497559</internalNodes>
          <leafValues>-0.10123345255851746 0.5560449957847595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 209 -0.016393113881349564</internalNodes>
          <leafValues>-0.6506120562553406 0.07694120705127716</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 99 0.04535543918609619</internalNodes>
          <leafValues>-0.1467645913362503 0.2828373908996582</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 505 0.04757259786128998</internalNodes>
          <leafValues>-0.21439196169376373 0.21154293417930603</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 374 -0.005509024485945702</internalNodes>
          <leafValues>0.4317571222782135 -0.10613850504159927</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 371 -0.0062026288360357285</internalNodes>
          <leafValues>0.4947746992111206 -0.07424388080835342</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 353 0.007908821105957031</internalNodes>
          <leafValues>-0.12875112891197205 0.3135510981082916</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 0.011158976703882217</internalNodes>
          <leafValues>0.06446854025125504 -0.604473888874054</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 570 -0.004401173442602158</internalNodes>
          <leafValues>-0.3636423349380493 0.09778594970703125</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 460 -0.006328444927930832</internalNodes>
          <leafValues>0.3309711515903473 -0.12487366795539856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 583 -0.004925468936562538</internalNodes>
          <leafValues>-0.5174331068992615 0.07784266024827957</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 228 -0.0041691605001688</internalNodes>
          <leafValues>0.34423184394836426 -0.10797406733036041</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 26 -0.07174405455589294</internalNodes>
          <leafValues>0.23838481307029724 -0.14328418672084808</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 129 0.0629120022058487</internalNodes>
          <leafValues>0.047667164355516434 -0.7216349244117737</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 398 -0.01030934602022171</internalNodes>
          <leafValues>0.34026142954826355 -0.1122254878282547</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 220 0.02998204529285431</internalNodes>
          <leafValues>0.059497833251953125 -0.6786229610443115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 45 0.023185256868600845</internalNodes>
          <leafValues>-0.0758090689778328 0.489132821559906</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 39 0.031154796481132507</internalNodes>
          <leafValues>-0.10751597583293915 0.32915741205215454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 55 -0.020525604486465454</internalNodes>
          <leafValues>0.1418180614709854 -0.24177642166614532</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 112 0.010512646287679672</internalNodes>
          <leafValues>-0.1243581622838974 0.3096180558204651</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 550 0.007740974426269531</internalNodes>
          <leafValues>-0.15794314444065094 0.2179444581270218</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 119 -0.026955023407936096</internalNodes>
          <leafValues>0.2849978804588318 -0.12364568561315536</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 181 -0.0027331486344337463</internalNodes>
          <leafValues>0.31547215580940247 -0.10647844523191452</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 324 0.028592854738235474</internalNodes>
          <leafValues>0.06759881228208542 -0.5492238402366638</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>41</maxWeakCount>
      <stageThreshold>-1.017128348350525</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 156 -0.17436695098876953</internalNodes>
          <leafValues>0.4885954260826111 -0.2109704613685608</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 31 -0.41443923115730286</internalNodes>
          <leafValues>0.48235395550727844 -0.17563067376613617</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 487 -0.006180094555020332</internalNodes>
          <leafValues>0.5944676399230957 -0.0924888327717781</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 482 -0.005172554403543472</internalNodes>
          <leafValues>0.41721615195274353 -0.16449427604675293</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 420 -0.0036975331604480743</internalNodes>
          <leafValues>0.4038807451725006 -0.1584620326757431</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 465 0.06394466757774353</internalNodes>
          <leafValues>-0.28806406259536743 0.260309636592865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 289 0.002981841564178467</internalNodes>
          <leafValues>-0.12905673682689667 0.3625560402870178</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 495 -0.03259815275669098</internalNodes>
          <leafValues>-0.525880753993988 0.10431359708309174</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 391 -0.005834519863128662</internalNodes>
          <leafValues>0.11977831274271011 -0.29348087310791016</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 332 0.005139872431755066</internalNodes>
          <leafValues>-0.09616459161043167 0.45330607891082764</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 381 -0.0017275679856538773</internalNodes>
          <leafValues>0.3787449598312378 -0.11280277371406555</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 566 -0.0029133446514606476</internalNodes>
          <leafValues>-0.43141382932662964 0.09385356307029724</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 30 -0.057095348834991455</internalNodes>
          <leafValues>0.27860498428344727 -0.1376960575580597</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 424 0.0038242973387241364</internalNodes>
          <leafValues>-0.10213753581047058 0.3936690390110016</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 215 0.03392349183559418</internalNodes>
          <leafValues>0.0882406234741211 -0.4930146038532257</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 107 -0.15856298804283142</internalNodes>
          <leafValues>-0.5039688348770142 0.0672883540391922</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 240 0.008256524801254272</internalNodes>
          <leafValues>-0.3389812409877777 0.11105906218290329</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 75 -0.0031439159065485</internalNodes>
          <leafValues>-0.37976616621017456 0.09321856498718262</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 332 -0.005472630262374878</internalNodes>
          <leafValues>0.389458566904068 -0.1023068055510521</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 0 -0.004476672038435936</internalNodes>
          <leafValues>-0.3942321538925171 0.09763183444738388</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 151 -0.0018777605146169662</internalNodes>
          <leafValues>-0.3557053208351135 0.09510883688926697</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 480 -0.0012784525752067566</internalNodes>
          <leafValues>0.27123063802719116 -0.1268952190876007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 142 -0.08177933841943741</internalNodes>
          <leafValues>-0.6263164281845093 0.05258163809776306</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 469 0.009131677448749542</internalNodes>
          <leafValues>-0.19822965562343597 0.17566204071044922</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 380 -0.005765954032540321</internalNodes>
          <leafValues>0.5792253017425537 -0.05955778807401657</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 185 0.0015091956593096256</internalNodes>
          <leafValues>0.06486614793539047 -0.4952693581581116</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 316 0.007960069924592972</internalNodes>
          <leafValues>-0.08311204612255096 0.3935569226741791</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 311 -0.005509264767169952</internalNodes>
          <leafValues>0.395351380109787 -0.09337783604860306</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 310 -0.024661369621753693</internalNodes>
          <leafValues>-0.5845956206321716 0.06341053545475006</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 22 0.0026581482961773872</internalNodes>
          <leafValues>0.05785509571433067 -0.5029621720314026</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 29 -0.11784493923187256</internalNodes>
          <leafValues>0.4650545120239258 -0.07137386500835419</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 139 -0.08269824087619781</internalNodes>
          <leafValues>-0.4750595986843109 0.07812631130218506</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 577 -0.003605901263654232</internalNodes>
          <leafValues>-0.6190686225891113 0.04310845583677292</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 548 0.011380448937416077</internalNodes>
          <leafValues>-0.18094417452812195 0.1680750697851181</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 48 0.007842659950256348</internalNodes>
          <leafValues>0.0940670445561409 -0.33570465445518494</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 205 0.0038316715508699417</internalNodes>
          <leafValues>-0.08462795615196228 0.35971781611442566</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 91 -0.053151048719882965</internalNodes>
          <leafValues>0.26896795630455017 -0.11170250922441483</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 67 0.05356849730014801</internalNodes>
          <leafValues>-0.0637882798910141 0.5534981489181519</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 376 0.0028770193457603455</internalNodes>
          <leafValues>-0.09960462898015976 0.2629442512989044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 472 -0.011029213666915894</internalNodes>
          <leafValues>0.285656213760376 -0.11422432959079742</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 141 0.026598945260047913</internalNodes>
          <leafValues>0.047220971435308456 -0.7249407172203064</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>44</maxWeakCount>
      <stageThreshold>-1.0509376525878906</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 304 0.053090766072273254</internalNodes>
          <leafValues>-0.13329675793647766 0.5548141002655029</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 52 -0.07080119848251343</internalNodes>
          <leafValues>0.256789892911911 -0.3213787078857422</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 433 -0.004451621323823929</internalNodes>
          <leafValues>0.3822973370552063 -0.14587928354740143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 421 -0.005411062389612198</internalNodes>
          <leafValues>0.38611331582069397 -0.17886386811733246</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 279 -0.008281596004962921</internalNodes>
          <leafValues>0.15349744260311127 -0.30746063590049744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 507 0.028164997696876526</internalNodes>
          <leafValues>0.08861073851585388 -0.5428670048713684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 169 -0.11577240377664566</internalNodes>
          <leafValues>-0.8141704201698303 0.05083605274558067</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 273 0.008330002427101135</internalNodes>
          <leafValues>-0.09106694161891937 0.557428777217865</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 5 0.002075968310236931</internalNodes>
          <leafValues>0.11385829746723175 -0.35858967900276184</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 397 0.006895832717418671</internalNodes>
          <leafValues>-0.08254095911979675 0.453095018863678</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 426 -0.0036880746483802795</internalNodes>
          <leafValues>0.306307852268219 -0.14095380902290344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 414 0.2062496542930603</internalNodes>
          <leafValues>-0.10001266747713089 0.3974030315876007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 411 -0.0027945861220359802</internalNodes>
          <leafValues>0.2880110442638397 -0.1653393656015396</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 438 0.001050565391778946</internalNodes>
          <leafValues>-0.265546053647995 0.1817268580198288</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 519 -0.0015789307653903961</internalNodes>
          <leafValues>0.31825581192970276 -0.126454159617424</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 567 0.003934722393751144</internalNodes>
          <leafValues>0.10050811618566513 -0.41362589597702026</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 44 0.034406498074531555</internalNodes>
          <leafValues>-0.09965157508850098 0.3562299907207489</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 115 -0.09598170220851898</internalNodes>
          <leafValues>0.22541503608226776 -0.1568772792816162</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 515 -0.004212634637951851</internalNodes>
          <leafValues>0.3617957532405853 -0.1204066127538681</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 4 -0.002697112038731575</internalNodes>
          <leafValues>-0.2871082127094269 0.13597629964351654</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 41 0.008661292493343353</internalNodes>
          <leafValues>-0.2374696135520935 0.13052113354206085</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 528 0.0014130892232060432</internalNodes>
          <leafValues>-0.09856535494327545 0.34641024470329285</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 199 0.015096902847290039</internalNodes>
          <leafValues>0.08402436226606369 -0.4069536626338959</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 204 0.004902329295873642</internalNodes>
          <leafValues>-0.08092924952507019 0.4297485947608948</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 267 -0.013949010521173477</internalNodes>
          <leafValues>-0.4062643051147461 0.08696822822093964</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 264 0.03206166625022888</internalNodes>
          <leafValues>0.04503800719976425 -0.6428999900817871</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 146 -0.03028334677219391</internalNodes>
          <leafValues>0.3279435634613037 -0.10514652729034424</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 468 -0.004165779799222946</internalNodes>
          <leafValues>0.289020836353302 -0.0981212854385376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 168 -0.03230367973446846</internalNodes>
          <leafValues>-0.7426540851593018 0.041105955839157104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 562 -0.008047699928283691</internalNodes>
          <leafValues>-0.4463184177875519 0.060649096965789795</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 34 0.15044887363910675</internalNodes>
          <leafValues>0.03459837660193443 -0.8232700228691101</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 451 -0.00024748966097831726</internalNodes>
          <leafValues>0.15373864769935608 -0.19536234438419342</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 434 0.001971581019461155</internalNodes>
          <leafValues>-0.084112748503685 0.33511418104171753</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 154 -0.006539560854434967</internalNodes>
          <leafValues>-0.5402635335922241 0.06965378671884537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 418 0.003409832715988159</internalNodes>
          <leafValues>-0.10989663749933243 0.3124804198741913</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 304 0.09499719738960266</internalNodes>
          <leafValues>-0.05785592272877693 0.4315878748893738</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 327 0.0025917384773492813</internalNodes>
          <leafValues>-0.10490732640028 0.2869485914707184</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 422 -0.013799116015434265</internalNodes>
          <leafValues>-0.5080945491790771 0.06107654795050621</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 276 0.019792713224887848</internalNodes>
          <leafValues>0.03738853707909584 -0.7343266606330872</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 348 0.0011520404368638992</internalNodes>
          <leafValues>-0.1500183641910553 0.18242301046848297</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 442 0.007180090993642807</internalNodes>
          <leafValues>0.045435257256031036 -0.6763005256652832</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 102 0.019590117037296295</internalNodes>
          <leafValues>-0.05295291915535927 0.6271710395812988</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 10 -0.060279086232185364</internalNodes>
          <leafValues>0.2521173655986786 -0.10331946611404419</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 69 0.0020731911063194275</internalNodes>
          <leafValues>0.09510792791843414 -0.3140110969543457</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>55</maxWeakCount>
      <stageThreshold>-1.0197981595993042</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 162 -0.09124204516410828</internalNodes>
          <leafValues>0.52304607629776 -0.06389610469341278</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 16 0.016067296266555786</internalNodes>
          <leafValues>-0.21168771386146545 0.2799955904483795</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 530 0.005949994549155235</internalNodes>
          <leafValues>-0.08310958743095398 0.6385807394981384</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 476 -0.007053244858980179</internalNodes>
          <leafValues>0.4780785143375397 -0.13931769132614136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 161 -0.019799277186393738</internalNodes>
          <leafValues>0.35359987616539 -0.1334061175584793</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 413 0.1263234168291092</internalNodes>
          <leafValues>-0.19601550698280334 0.2407844364643097</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 259 -0.007648345082998276</internalNodes>
          <leafValues>0.4620146155357361 -0.11740896850824356</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 283 0.004089565947651863</internalNodes>
          <leafValues>-0.10229185968637466 0.48202016949653625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 190 0.5004973411560059</internalNodes>
          <leafValues>0.06871204078197479 -0.6105054616928101</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 557 -0.008736111223697662</internalNodes>
          <leafValues>-0.4438667595386505 0.11477599292993546</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 237 0.014990285038948059</internalNodes>
          <leafValues>-0.3826169967651367 0.08677684515714645</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 564 0.002663087099790573</internalNodes>
          <leafValues>0.12398061901330948 -0.29011040925979614</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 478 -0.0017593856900930405</internalNodes>
          <leafValues>0.3025152087211609 -0.10873133689165115</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 163 -0.08886007219552994</internalNodes>
          <leafValues>0.42155811190605164 -0.07854212075471878</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 373 0.0056220851838588715</internalNodes>
          <leafValues>-0.09044323116540909 0.3951353132724762</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 463 0.005189754068851471</internalNodes>
          <leafValues>-0.24941039085388184 0.14584551751613617</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 86 -0.005706954747438431</internalNodes>
          <leafValues>0.33285123109817505 -0.11187190562486649</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 239 0.0013238545507192612</internalNodes>
          <leafValues>-0.11329773813486099 0.25799158215522766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 278 -0.06973136961460114</internalNodes>
          <leafValues>-0.7993103265762329 0.04415980353951454</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 578 -0.007403522729873657</internalNodes>
          <leafValues>-0.3643854856491089 0.08672421425580978</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 455 0.13173815608024597</internalNodes>
          <leafValues>0.04801379516720772 -0.6194201707839966</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 527 -0.0021941084414720535</internalNodes>
          <leafValues>0.2956606149673462 -0.09691958874464035</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 72 -0.003885079175233841</internalNodes>
          <leafValues>-0.25616443157196045 0.11962391436100006</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 383 0.0009653344750404358</internalNodes>
          <leafValues>-0.20228643715381622 0.14381305873394012</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 147 -0.03177005052566528</internalNodes>
          <leafValues>0.2818639874458313 -0.09915599226951599</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 14 -0.20001953840255737</internalNodes>
          <leafValues>0.3529713451862335 -0.0901956558227539</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 46 -0.0025554168969392776</internalNodes>
          <leafValues>-0.2841043770313263 0.09209027886390686</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 218 0.004515025764703751</internalNodes>
          <leafValues>-0.08703280985355377 0.3293944001197815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 415 0.0009773289784789085</internalNodes>
          <leafValues>-0.08559633791446686 0.2997160851955414</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 222 -0.024653669446706772</internalNodes>
          <leafValues>-0.42100054025650024 0.07368792593479156</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 445 -0.0014733970165252686</internalNodes>
          <leafValues>0.14908812940120697 -0.178262397646904</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 417 0.0037625469267368317</internalNodes>
          <leafValues>-0.058873649686574936 0.46553289890289307</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 7 -0.005704609677195549</internalNodes>
          <leafValues>-0.3509817123413086 0.0823400542140007</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 195 0.06106072664260864</internalNodes>
          <leafValues>0.03274683281779289 -0.7467408180236816</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 363 0.0056624822318553925</internalNodes>
          <leafValues>-0.07861704379320145 0.3777520954608917</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 244 0.001226864755153656</internalNodes>
          <leafValues>-0.26038914918899536 0.11017285287380219</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 229 0.001743260771036148</internalNodes>
          <leafValues>-0.13682270050048828 0.20519830286502838</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 176 -0.12878641486167908</internalNodes>
          <leafValues>-0.46083736419677734 0.0617806538939476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 145 0.0005876608192920685</internalNodes>
          <leafValues>-0.18201297521591187 0.15321585536003113</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 201 -0.0016688695177435875</internalNodes>
          <leafValues>0.2672688364982605 -0.11431271582841873</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 568 -0.002809440717101097</internalNodes>
          <leafValues>-0.3564460873603821 0.07906277477741241</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 563 -9.021908044815063e-05</internalNodes>
          <leafValues>-0.2130458652973175 0.13861383497714996</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 500 0.006770644336938858</internalNodes>
          <leafValues>-0.10056059062480927 0.29029637575149536</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 387 0.0021613463759422302</internalNodes>
          <leafValues>-0.16001109778881073 0.21101519465446472</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 248 0.018114686012268066</internalNodes>
          <leafValues>0.09314197301864624 -0.37503305077552795</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 114 0.00015266984701156616</internalNodes>
          <leafValues>0.1245509535074234 -0.20568856596946716</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 470 -0.0014662807807326317</internalNodes>
          <leafValues>0.39591315388679504 -0.07650137692689896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 171 0.023393310606479645</internalNodes>
          <leafValues>0.060707416385412216 -0.5387258529663086</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 544 0.005198586732149124</internalNodes>
          <leafValues>-0.12124451994895935 0.22376686334609985</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 358 -0.006630145013332367</internalNodes>
          <leafValues>0.360808789730072 -0.07356210052967072</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 54 -0.045949406921863556</internalNodes>
          <leafValues>0.3000664710998535 -0.07889343798160553</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 223 -0.0390554741024971</internalNodes>
          <leafValues>-0.38447877764701843 0.07304579019546509</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 345 -0.007548235356807709</internalNodes>
          <leafValues>0.1311967819929123 -0.20731472969055176</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 78 -0.5476657152175903</internalNodes>
          <leafValues>-0.9694697260856628 0.026261262595653534</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 448 0.008647583425045013</internalNodes>
          <leafValues>-0.13194401562213898 0.21653637290000916</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>51</maxWeakCount>
      <stageThreshold>-0.9630224108695984</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 360 0.06205981969833374</internalNodes>
          <leafValues>-0.08844275772571564 0.5216554403305054</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 122 -0.0029361769556999207</internalNodes>
          <leafValues>0.27013081312179565 -0.25277507305145264</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 158 -0.15095305442810059</internalNodes>
          <leafValues>0.16439086198806763 -0.28982704877853394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 9 -0.013315513730049133</internalNodes>
          <leafValues>-0.3957321047782898 0.10978934913873672</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 487 -0.004416944459080696</internalNodes>
          <leafValues>0.39178913831710815 -0.10946806520223618</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 197 -0.05196519196033478</internalNodes>
          <leafValues>-0.6203774809837341 0.05226621404290199</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 518 -0.002014150843024254</internalNodes>
          <leafValues>0.4301338195800781 -0.09872424602508545</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 320 0.005885910242795944</internalNodes>
          <leafValues>-0.12595784664154053 0.3824376165866852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 327 -0.003715645521879196</internalNodes>
          <leafValues>0.3812575936317444 -0.09047200530767441</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 338 0.04301232099533081</internalNodes>
          <leafValues>-0.2648966312408447 0.14990638196468353</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 513 0.0031467899680137634</internalNodes>
          <leafValues>-0.14362768828868866 0.2637134790420532</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 303 -0.008397627621889114</internalNodes>
          <leafValues>0.3110373616218567 -0.09836800396442413</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 148 0.030405864119529724</internalNodes>
          <leafValues>-0.12918531894683838 0.3090631067752838</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 506 0.007938500493764877</internalNodes>
          <leafValues>0.08213286846876144 -0.4591183662414551</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 341 0.006004843860864639</internalNodes>
          <leafValues>-0.08210507780313492 0.3961680829524994</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 138 0.056892842054367065</internalNodes>
          <leafValues>0.060904957354068756 -0.5950382947921753</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 342 0.004201866686344147</internalNodes>
          <leafValues>-0.10648170113563538 0.3275183141231537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 531 0.004425877705216408</internalNodes>
          <leafValues>-0.05315006524324417 0.5406596064567566</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 106 -0.0571196973323822</internalNodes>
          <leafValues>0.3728850483894348 -0.09751564264297485</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 585 -0.003301972523331642</internalNodes>
          <leafValues>-0.5019669532775879 0.05283531919121742</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 318 0.018090158700942993</internalNodes>
          <leafValues>0.04793383926153183 -0.617775022983551</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 343 -0.09069310128688812</internalNodes>
          <leafValues>0.7049139738082886 -0.04892981797456741</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 74 -0.2701489329338074</internalNodes>
          <leafValues>0.27620014548301697 -0.10085257142782211</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 483 -0.00335577130317688</internalNodes>
          <leafValues>0.2275247871875763 -0.12183886766433716</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 427 0.04417659342288971</internalNodes>
          <leafValues>0.06538603454828262 -0.4759751856327057</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 317 0.013901777565479279</internalNodes>
          <leafValues>0.0488726906478405 -0.5419280529022217</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 97 0.0034469086676836014</internalNodes>
          <leafValues>0.06762328743934631 -0.3785906434059143</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 370 0.0015940163284540176</internalNodes>
          <leafValues>-0.09359977394342422 0.30365076661109924</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 581 0.005902180448174477</internalNodes>
          <leafValues>0.051176197826862335 -0.5080109238624573</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 234 -0.0034632422029972076</internalNodes>
          <leafValues>0.21447968482971191 -0.1254364401102066</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 489 0.0011472571641206741</internalNodes>
          <leafValues>-0.24897852540016174 0.11008825153112411</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 193 -0.041034549474716187</internalNodes>
          <leafValues>0.09784970432519913 -0.2705080807209015</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 202 0.006603453308343887</internalNodes>
          <leafValues>-0.09246500581502914 0.31406301259994507</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 -0.005439132452011108</internalNodes>
          <leafValues>0.3281446099281311 -0.09814189374446869</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 208 -0.021038394421339035</internalNodes>
          <leafValues>-0.8562718629837036 0.03562377765774727</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 221 0.01791444420814514</internalNodes>
          <leafValues>0.03281758353114128 -0.6051779985427856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 394 -0.052890270948410034</internalNodes>
          <leafValues>-0.561979353427887 0.03894050791859627</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 402 0.003364674746990204</internalNodes>
          <leafValues>-0.10488521307706833 0.2851978540420532</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 47 0.002202661707997322</internalNodes>
          <leafValues>0.0884179100394249 -0.33413413166999817</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 164 0.036315202713012695</internalNodes>
          <leafValues>0.0377582386136055 -0.6393424272537231</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 350 0.010163731873035431</internalNodes>
          <leafValues>-0.06511131674051285 0.4313766658306122</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 18 0.06708133220672607</internalNodes>
          <leafValues>-0.04171184077858925 0.54439377784729</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 -0.02316512167453766</internalNodes>
          <leafValues>-0.6017774939537048 0.05273011699318886</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 307 0.003816068172454834</internalNodes>
          <leafValues>-0.12123066186904907 0.2662128508090973</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 61 -0.03650170564651489</internalNodes>
          <leafValues>0.4304586350917816 -0.058360204100608826</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 587 -0.0032792706042528152</internalNodes>
          <leafValues>-0.440498948097229 0.06889842450618744</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 325 0.0627230554819107</internalNodes>
          <leafValues>-0.2874024212360382 0.07625476270914078</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 251 0.03769470751285553</internalNodes>
          <leafValues>-0.03925435617566109 0.7034642100334167</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 516 0.04590113088488579</internalNodes>
          <leafValues>0.040459029376506805 -0.7596606612205505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 94 -0.005788829177618027</internalNodes>
          <leafValues>-0.517717182636261 0.040348831564188004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 379 -0.0018146596848964691</internalNodes>
          <leafValues>0.27259519696235657 -0.09395784884691238</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>47</maxWeakCount>
      <stageThreshold>-0.8940519094467163</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 297 -0.07364557683467865</internalNodes>
          <leafValues>0.47352832555770874 -0.29344263672828674</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 37 -0.26614654064178467</internalNodes>
          <leafValues>0.3976898491382599 -0.18320293724536896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 512 0.0028422363102436066</internalNodes>
          <leafValues>-0.1776653528213501 0.2262144833803177</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 242 0.008084990084171295</internalNodes>
          <leafValues>-0.23557627201080322 0.14435885846614838</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 412 0.008474603295326233</internalNodes>
          <leafValues>-0.07797043770551682 0.474541574716568</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 357 0.0071787647902965546</internalNodes>
          <leafValues>-0.11900432407855988 0.39522385597229004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 555 0.0028974562883377075</internalNodes>
          <leafValues>-0.20892001688480377 0.1660357117652893</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 50 -0.002768857404589653</internalNodes>
          <leafValues>-0.42254143953323364 0.08211702853441238</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 71 0.0031648091971874237</internalNodes>
          <leafValues>0.0997861698269844 -0.3017297387123108</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 291 -0.006825339049100876</internalNodes>
          <leafValues>0.28645843267440796 -0.12487049400806427</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 236 0.0036672260612249374</internalNodes>
          <leafValues>-0.08537560701370239 0.32305091619491577</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 440 -0.005128409713506699</internalNodes>
          <leafValues>-0.6123983263969421 0.049646880477666855</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 565 -0.006460992619395256</internalNodes>
          <leafValues>-0.48668837547302246 0.06198789179325104</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 231 -0.07191183418035507</internalNodes>
          <leafValues>-0.6620898842811584 0.039211951196193695</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 453 0.006249077618122101</internalNodes>
          <leafValues>-0.10432258993387222 0.2725570499897003</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 447 -0.01294650137424469</internalNodes>
          <leafValues>0.3406921327114105 -0.0963321104645729</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 504 0.006387082859873772</internalNodes>
          <leafValues>0.05655556172132492 -0.4786495566368103</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 219 -0.00849972665309906</internalNodes>
          <leafValues>-0.4175989329814911 0.0646013617515564</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 309 -0.004424184560775757</internalNodes>
          <leafValues>0.10295926034450531 -0.2645232379436493</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 274 0.001796077936887741</internalNodes>
          <leafValues>-0.11003128439188004 0.24595163762569427</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 70 -0.004860417917370796</internalNodes>
          <leafValues>-0.39972564578056335 0.07087582349777222</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 179 -0.0046313852071762085</internalNodes>
          <leafValues>0.27487218379974365 -0.09276493638753891</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 19 -0.08678200840950012</internalNodes>
          <leafValues>0.2989671230316162 -0.09309293329715729</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 174 0.02143661305308342</internalNodes>
          <leafValues>0.050058864057064056 -0.610651969909668</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 272 0.010464712977409363</internalNodes>
          <leafValues>-0.05230586230754852 0.5315326452255249</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 192 0.0046773627400398254</internalNodes>
          <leafValues>0.06627450883388519 -0.4126523435115814</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 82 -0.06578658521175385</internalNodes>
          <leafValues>-0.5718994736671448 0.03878625109791756</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 184 -0.0012374171055853367</internalNodes>
          <leafValues>-0.3843786418437958 0.06404222548007965</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 272 -0.002874765545129776</internalNodes>
          <leafValues>0.2575336992740631 -0.09812171012163162</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 196 0.08754387497901917</internalNodes>
          <leafValues>0.03480982407927513 -0.7546985149383545</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 66 0.11116255819797516</internalNodes>
          <leafValues>-0.04999697580933571 0.531547486782074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 579 0.0025387974455952644</internalNodes>
          <leafValues>0.0716729387640953 -0.462393194437027</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 351 -0.009614191949367523</internalNodes>
          <leafValues>0.2528921067714691 -0.10962828248739243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 444 0.0037441402673721313</internalNodes>
          <leafValues>-0.17890262603759766 0.23809461295604706</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 365 0.0014512203633785248</internalNodes>
          <leafValues>-0.125663161277771 0.21254011988639832</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 104 -0.009336523711681366</internalNodes>
          <leafValues>0.12233176827430725 -0.20111671090126038</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 302 -0.005537018179893494</internalNodes>
          <leafValues>0.251093327999115 -0.10787667334079742</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 287 -0.008365511894226074</internalNodes>
          <leafValues>0.31519633531570435 -0.07892100512981415</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 323 0.007954273372888565</internalNodes>
          <leafValues>0.08056703954935074 -0.3356333374977112</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 582 0.003536071628332138</internalNodes>
          <leafValues>0.05153072625398636 -0.5574179887771606</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 441 0.003988079726696014</internalNodes>
          <leafValues>0.03449912741780281 -0.619777500629425</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 536 0.009790994226932526</internalNodes>
          <leafValues>-0.0990549698472023 0.2640988528728485</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 167 0.09073048830032349</internalNodes>
          <leafValues>0.03289799764752388 -0.6923759579658508</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 64 0.0067434851080179214</internalNodes>
          <leafValues>0.03985002264380455 -0.5289753675460815</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 79 -0.3019182085990906</internalNodes>
          <leafValues>-0.5586975812911987 0.039893653243780136</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 559 -0.006137575954198837</internalNodes>
          <leafValues>-0.32700908184051514 0.07796956598758698</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 90 0.019830375909805298</internalNodes>
          <leafValues>-0.2474984973669052 0.08999793231487274</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>48</maxWeakCount>
      <stageThreshold>-0.9000840783119202</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 300 0.05653999745845795</internalNodes>
          <leafValues>-0.1464684009552002 0.4340062141418457</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 128 -0.013887733221054077</internalNodes>
          <leafValues>0.41324615478515625 -0.1272556334733963</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 501 0.049497008323669434</internalNodes>
          <leafValues>-0.07829712331295013 0.6261734962463379</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 399 -0.01379377767443657</internalNodes>
          <leafValues>0.2755265533924103 -0.17144836485385895</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 457 0.004075683653354645</internalNodes>
          <leafValues>-0.08235585689544678 0.326789528131485</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 449 0.013138458132743835</internalNodes>
          <leafValues>-0.16755922138690948 0.27646052837371826</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 250 0.0008320319466292858</internalNodes>
          <leafValues>0.10381024330854416 -0.3659795820713043</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 108 -0.004324503242969513</internalNodes>
          <leafValues>0.2975722849369049 -0.11015687882900238</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 430 0.004040049389004707</internalNodes>
          <leafValues>-0.10173036903142929 0.38003209233283997</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 93 0.0027317721396684647</internalNodes>
          <leafValues>0.07145876437425613 -0.4953182637691498</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 498 0.008261322975158691</internalNodes>
          <leafValues>-0.20088429749011993 0.1723680943250656</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 342 -0.0038600657135248184</internalNodes>
          <leafValues>0.28940609097480774 -0.10478456318378448</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 464 -0.027260303497314453</internalNodes>
          <leafValues>0.15258434414863586 -0.22074320912361145</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 517 0.011825408786535263</internalNodes>
          <leafValues>0.043969396501779556 -0.5523279309272766</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 485 0.0026934202760457993</internalNodes>
          <leafValues>-0.07825259864330292 0.3572513461112976</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 268 0.01905898004770279</internalNodes>
          <leafValues>0.04067729786038399 -0.658401608467102</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 508 0.0019371574744582176</internalNodes>
          <leafValues>0.035065725445747375 -0.6607813239097595</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 416 -0.0038179662078619003</internalNodes>
          <leafValues>0.34903210401535034 -0.0848013237118721</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 576 0.0018167030066251755</internalNodes>
          <leafValues>0.10016833990812302 -0.259032666683197</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 481 -0.0031054671853780746</internalNodes>
          <leafValues>0.2688339054584503 -0.1126747652888298</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 535 -0.0030032354407012463</internalNodes>
          <leafValues>-0.7048642039299011 0.04141175374388695</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 313 -0.005441289395093918</internalNodes>
          <leafValues>0.3011435568332672 -0.09483654797077179</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 89 -0.02283363789319992</internalNodes>
          <leafValues>-0.4375784397125244 0.05553966760635376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 339 0.006262443959712982</internalNodes>
          <leafValues>-0.09708117693662643 0.28122401237487793</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 150 -0.005102724302560091</internalNodes>
          <leafValues>-0.7775625586509705 0.03592436760663986</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 42 0.0032228827476501465</internalNodes>
          <leafValues>-0.2084801346063614 0.10816705226898193</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 296 -0.008764239028096199</internalNodes>
          <leafValues>-0.5737102031707764 0.042562954127788544</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 419 0.0068299416452646255</internalNodes>
          <leafValues>-0.05141818895936012 0.620363712310791</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 355 -0.11522696167230606</internalNodes>
          <leafValues>-0.5544556379318237 0.047838788479566574</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 249 -0.000670257955789566</internalNodes>
          <leafValues>0.14788690209388733 -0.1711074858903885</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 388 -0.008408898487687111</internalNodes>
          <leafValues>-0.3443443775177002 0.07894410938024521</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 369 -0.06014386564493179</internalNodes>
          <leafValues>0.6550458073616028 -0.04486561566591263</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 131 -0.002644851803779602</internalNodes>
          <leafValues>0.1358887106180191 -0.16613070666790009</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 25 -0.03318960964679718</internalNodes>
          <leafValues>0.3762020766735077 -0.06868771463632584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 428 0.012348493561148643</internalNodes>
          <leafValues>0.04238482937216759 -0.6262142062187195</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 32 -0.004099804908037186</internalNodes>
          <leafValues>-0.28156763315200806 0.08181393891572952</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 105 0.18462657928466797</internalNodes>
          <leafValues>-0.05771031230688095 0.46539005637168884</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 187 0.19868388772010803</internalNodes>
          <leafValues>0.056929051876068115 -0.4983101189136505</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 133 -0.07267887145280838</internalNodes>
          <leafValues>-0.6932185888290405 0.027064012363553047</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 38 0.011746153235435486</internalNodes>
          <leafValues>-0.1928200125694275 0.11432940512895584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 65 0.00675075501203537</internalNodes>
          <leafValues>0.05267171561717987 -0.45752468705177307</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 166 0.07146658003330231</internalNodes>
          <leafValues>0.03134112060070038 -0.7107234597206116</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 523 0.0019751619547605515</internalNodes>
          <leafValues>-0.09232152998447418 0.260354220867157</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 584 0.008005253970623016</internalNodes>
          <leafValues>0.03541392832994461 -0.6929465532302856</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 393 0.003916651010513306</internalNodes>
          <leafValues>-0.1059841588139534 0.21200841665267944</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 458 0.00642772763967514</internalNodes>
          <leafValues>-0.0885605737566948 0.28216636180877686</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 401 0.048495516180992126</internalNodes>
          <leafValues>-0.2826126515865326 0.08986271917819977</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 404 0.0032505765557289124</internalNodes>
          <leafValues>-0.13068841397762299 0.17643141746520996</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>58</maxWeakCount>
      <stageThreshold>-0.9242110848426819</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 305 0.07954816520214081</internalNodes>
          <leafValues>-0.021750126034021378 0.4958847761154175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 546 0.0029496997594833374</internalNodes>
          <leafValues>-0.1823722869157791 0.20659585297107697</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 103 -0.02913627028465271</internalNodes>
          <leafValues>0.13937856256961823 -0.24978534877300262</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 0.005971901118755341</internalNodes>
          <leafValues>-0.08527592569589615 0.5154404044151306</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 265 0.006277140229940414</internalNodes>
          <leafValues>-0.130981907248497 0.48678237199783325</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 301 -0.04002499580383301</internalNodes>
          <leafValues>0.09668581932783127 -0.3435795307159424</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 375 -0.0030160918831825256</internalNodes>
          <leafValues>0.2778349816799164 -0.11689763516187668</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 373 0.0067396461963653564</internalNodes>
          <leafValues>-0.08635213226079941 0.3763527274131775</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 186 -0.0013362709432840347</internalNodes>
          <leafValues>-0.33304813504219055 0.08995910733938217</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 73 0.008254088461399078</internalNodes>
          <leafValues>0.1186424195766449 -0.3049165606498718</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 243 0.0017471164464950562</internalNodes>
          <leafValues>-0.28986436128616333 0.1077408418059349</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 170 0.006209872663021088</internalNodes>
          <leafValues>-0.09061426669359207 0.36773619055747986</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 586 -0.002465049736201763</internalNodes>
          <leafValues>-0.40433070063591003 0.07312792539596558</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 210 -0.02739207074046135</internalNodes>
          <leafValues>-0.7647176384925842 0.03760005161166191</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 390 -0.0006323624402284622</internalNodes>
          <leafValues>0.1559186428785324 -0.16151967644691467</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 207 0.003186061978340149</internalNodes>
          <leafValues>-0.1167181134223938 0.26786911487579346</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 439 -0.005570076406002045</internalNodes>
          <leafValues>-0.642510712146759 0.048233792185783386</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 12 -0.008744873106479645</internalNodes>
          <leafValues>-0.2660057246685028 0.08568233996629715</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 238 0.002407565712928772</internalNodes>
          <leafValues>-0.19508789479732513 0.12085840106010437</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 76 -0.003562968224287033</internalNodes>
          <leafValues>-0.3087577521800995 0.07560944557189941</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 224 -0.07223010808229446</internalNodes>
          <leafValues>-0.5915562510490417 0.04246173053979874</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 474 -0.0022797640413045883</internalNodes>
          <leafValues>0.3222348690032959 -0.08759849518537521</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 420 0.0011986605823040009</internalNodes>
          <leafValues>-0.12557487189769745 0.2528867721557617</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 425 0.0010318532586097717</internalNodes>
          <leafValues>-0.26574772596359253 0.11267103254795074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 359 -0.009429845958948135</internalNodes>
          <leafValues>-0.3316764235496521 0.07045885920524597</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 462 0.007580071687698364</internalNodes>
          <leafValues>-0.10506214201450348 0.2590230405330658</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 446 -0.02029857411980629</internalNodes>
          <leafValues>-0.41684791445732117 0.059518758207559586</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 361 -0.002114439383149147</internalNodes>
          <leafValues>0.3224402070045471 -0.08618596941232681</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 406 -0.0012086741626262665</internalNodes>
          <leafValues>0.2299530804157257 -0.12474151700735092</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 377 0.008676901459693909</internalNodes>
          <leafValues>0.05346033722162247 -0.5131569504737854</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 541 0.03156391531229019</internalNodes>
          <leafValues>-0.09712745994329453 0.25316470861434937</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 333 -0.001836441457271576</internalNodes>
          <leafValues>0.18303394317626953 -0.14632870256900787</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 246 0.0071207694709300995</internalNodes>
          <leafValues>-0.09061206877231598 0.23774442076683044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 62 0.008106157183647156</internalNodes>
          <leafValues>-0.08266711980104446 0.32648056745529175</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 493 0.01312679797410965</internalNodes>
          <leafValues>0.03911282494664192 -0.6266939640045166</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 299 -0.00947379320859909</internalNodes>
          <leafValues>0.18443261086940765 -0.12542225420475006</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 558 -0.0007189400494098663</internalNodes>
          <leafValues>-0.266997367143631 0.08969055861234665</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 403 -0.01036333292722702</internalNodes>
          <leafValues>0.37504109740257263 -0.06514929980039597</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 408 -0.02629108354449272</internalNodes>
          <leafValues>0.7197129726409912 -0.02531398832798004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 252 0.049752429127693176</internalNodes>
          <leafValues>0.04248917102813721 -0.6031656861305237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 160 -0.08904047310352325</internalNodes>
          <leafValues>-0.3416053354740143 0.05780521780252457</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 157 0.007960781455039978</internalNodes>
          <leafValues>0.07854786515235901 -0.2825889587402344</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 284 -0.016270801424980164</internalNodes>
          <leafValues>0.7042213678359985 -0.039899636059999466</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 347 0.009302651509642601</internalNodes>
          <leafValues>0.04060889780521393 -0.6742518544197083</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 551 0.008140874095261097</internalNodes>
          <leafValues>0.02474171482026577 -0.6778457164764404</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 68 0.01573960855603218</internalNodes>
          <leafValues>0.029093384742736816 -0.6499626636505127</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 432 -0.0018901154398918152</internalNodes>
          <leafValues>0.2359427809715271 -0.10137566179037094</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 378 0.0039540622383356094</internalNodes>
          <leafValues>-0.06805689632892609 0.3644055426120758</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 40 0.004703104496002197</internalNodes>
          <leafValues>-0.18230435252189636 0.12707938253879547</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 561 0.0098769161850214</internalNodes>
          <leafValues>0.03957410529255867 -0.6438308954238892</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 286 0.003967907279729843</internalNodes>
          <leafValues>-0.07636230438947678 0.3391186594963074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 43 0.004014662466943264</internalNodes>
          <leafValues>0.04481273889541626 -0.657076895236969</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 389 -0.0016112551093101501</internalNodes>
          <leafValues>0.10239136964082718 -0.228000208735466</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 552 0.0026037395000457764</internalNodes>
          <leafValues>-0.17326465249061584 0.13746041059494019</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 155 -0.35003700852394104</internalNodes>
          <leafValues>-0.6710091233253479 0.032729096710681915</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 538 0.0052270591259002686</internalNodes>
          <leafValues>-0.12525710463523865 0.21002620458602905</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 521 0.02118394523859024</internalNodes>
          <leafValues>0.045032911002635956 -0.5127654075622559</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 152 0.03603103756904602</internalNodes>
          <leafValues>-0.04282795265316963 0.6100164651870728</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>63</maxWeakCount>
      <stageThreshold>-0.9141542911529541</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 96 -0.20739278197288513</internalNodes>
          <leafValues>0.4609929025173187 -0.12073490768671036</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 87 -0.2146090567111969</internalNodes>
          <leafValues>0.27134042978286743 -0.1739804744720459</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 110 0.014396823942661285</internalNodes>
          <leafValues>-0.2953830361366272 0.11293642967939377</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 49 -0.45064741373062134</internalNodes>
          <leafValues>-0.5659141540527344 0.05156450346112251</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 497 0.05468548834323883</internalNodes>
          <leafValues>-0.060321077704429626 0.5085397362709045</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 450 0.007462814450263977</internalNodes>
          <leafValues>-0.17337648570537567 0.17921362817287445</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 572 -0.004658129066228867</internalNodes>
          <leafValues>-0.34216734766960144 0.09585859626531601</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 226 -0.0071607232093811035</internalNodes>
          <leafValues>0.4662305414676666 -0.06534714251756668</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 217 0.010591279715299606</internalNodes>
          <leafValues>-0.0836990475654602 0.46230125427246094</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 277 -0.006684247404336929</internalNodes>
          <leafValues>-0.3228258490562439 0.09570478647947311</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 400 0.014910843223333359</internalNodes>
          <leafValues>0.06504915654659271 -0.4371289908885956</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 533 0.002273641526699066</internalNodes>
          <leafValues>-0.1214509978890419 0.22642312943935394</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 492 -0.005624737590551376</internalNodes>
          <leafValues>0.33120059967041016 -0.09683210402727127</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 571 -0.0021437860559672117</internalNodes>
          <leafValues>-0.6366912126541138 0.04939320683479309</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 385 0.0018177255988121033</internalNodes>
          <leafValues>0.07048828899860382 -0.3245196044445038</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 488 0.0006466787308454514</internalNodes>
          <leafValues>-0.1141064316034317 0.21172942221164703</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 285 0.011185169219970703</internalNodes>
          <leafValues>0.04641494154930115 -0.543838620185852</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 227 -0.01310055609792471</internalNodes>
          <leafValues>-0.7458789944648743 0.025186730548739433</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 547 -0.005680833011865616</internalNodes>
          <leafValues>-0.6315383911132812 0.0349026694893837</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 475 -0.0024099666625261307</internalNodes>
          <leafValues>0.23720648884773254 -0.10690298676490784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 471 0.005849048495292664</internalNodes>
          <leafValues>-0.10525384545326233 0.30393728613853455</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 484 -0.0031178034842014313</internalNodes>
          <leafValues>0.2064436674118042 -0.12345519661903381</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 117 0.006389310583472252</internalNodes>
          <leafValues>0.05893487110733986 -0.5025195479393005</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 314 -0.12910428643226624</internalNodes>
          <leafValues>-0.5368936657905579 0.043586503714323044</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 116 -0.0011510546319186687</internalNodes>
          <leafValues>-0.41360101103782654 0.07096174359321594</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 23 -0.11449161171913147</internalNodes>
          <leafValues>0.3793867230415344 -0.0704154297709465</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 35 0.08078610897064209</internalNodes>
          <leafValues>-0.046005599200725555 0.48536890745162964</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 28 0.038898006081581116</internalNodes>
          <leafValues>-0.08789220452308655 0.2977534532546997</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 230 -0.0055771395564079285</internalNodes>
          <leafValues>0.2458350956439972 -0.089433453977108</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 191 -0.0012467545457184315</internalNodes>
          <leafValues>-0.3670438230037689 0.05778122693300247</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 3 -0.00869026780128479</internalNodes>
          <leafValues>0.14718787372112274 -0.1585192084312439</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 88 -0.015259098261594772</internalNodes>
          <leafValues>-0.39265090227127075 0.05447351932525635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 113 0.01359984278678894</internalNodes>
          <leafValues>-0.11188243329524994 0.22612783312797546</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 109 -0.07051262259483337</internalNodes>
          <leafValues>0.24285227060317993 -0.1049346923828125</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 134 -0.08852565288543701</internalNodes>
          <leafValues>-0.7003415822982788 0.032504595816135406</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 366 -0.0015767524018883705</internalNodes>
          <leafValues>0.22457385063171387 -0.1103069856762886</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 456 0.004740618169307709</internalNodes>
          <leafValues>0.08131349831819534 -0.2686711251735687</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 85 -0.020834729075431824</internalNodes>
          <leafValues>-0.45220810174942017 0.047668248414993286</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 206 -0.002083051949739456</internalNodes>
          <leafValues>0.19535872340202332 -0.10337484627962112</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 352 0.0025155767798423767</internalNodes>
          <leafValues>-0.12653224170207977 0.17056970298290253</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 509 0.0017174817621707916</internalNodes>
          <leafValues>-0.10450465977191925 0.20702578127384186</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 510 -0.005051661282777786</internalNodes>
          <leafValues>0.23195524513721466 -0.09444283694028854</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 -0.0025130650028586388</internalNodes>
          <leafValues>-0.6385475397109985 0.0360795259475708</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 92 0.003026734571903944</internalNodes>
          <leafValues>0.02694310061633587 -0.693336009979248</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 143 -0.09578810632228851</internalNodes>
          <leafValues>-0.7209557294845581 0.027145901694893837</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 260 -0.006498783826828003</internalNodes>
          <leafValues>0.23589766025543213 -0.09768444299697876</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 132 0.018123023211956024</internalNodes>
          <leafValues>0.05675918981432915 -0.4654349982738495</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 247 -0.004268375225365162</internalNodes>
          <leafValues>-0.36572617292404175 0.04996104910969734</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 315 -0.005063995718955994</internalNodes>
          <leafValues>0.29134106636047363 -0.07463657110929489</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 211 -0.02157427743077278</internalNodes>
          <leafValues>-0.4326719343662262 0.05332484096288681</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 24 0.042658090591430664</internalNodes>
          <leafValues>-0.07826798409223557 0.27193212509155273</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 321 -0.005866788327693939</internalNodes>
          <leafValues>-0.31213247776031494 0.07648414373397827</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 254 -0.015925750136375427</internalNodes>
          <leafValues>-0.45649489760398865 0.04650639742612839</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 17 -0.014379456639289856</internalNodes>
          <leafValues>0.14824819564819336 -0.13617296516895294</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 511 -0.008582927286624908</internalNodes>
          <leafValues>0.25440216064453125 -0.0811067447066307</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 443 -0.0043393699452281</internalNodes>
          <leafValues>-0.6046907901763916 0.03442598134279251</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 266 0.005814652889966965</internalNodes>
          <leafValues>-0.06260506808757782 0.3527992069721222</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 172 -0.00758025050163269</internalNodes>
          <leafValues>0.06691586971282959 -0.31865400075912476</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 137 0.020895332098007202</internalNodes>
          <leafValues>0.05503465235233307 -0.40597498416900635</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 83 0.07770605385303497</internalNodes>
          <leafValues>-0.03407220542430878 0.6482653021812439</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 84 0.004748756065964699</internalNodes>
          <leafValues>0.06160927563905716 -0.36607739329338074</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 367 0.007231932133436203</internalNodes>
          <leafValues>-0.058977946639060974 0.4581841230392456</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 477 -0.0013313740491867065</internalNodes>
          <leafValues>0.16754741966724396 -0.11156696081161499</leafValues>
        </_>
      </weakClassifiers>
    </_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>67</maxWeakCount>
      <stageThreshold>-0.8312187790870667</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 59 -0.1288597732782364</internalNodes>
          <leafValues>0.5118203163146973 0.02467474155128002</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 121 -0.002086646854877472</internalNodes>
          <leafValues>0.2196340411901474 -0.22272120416164398</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 77 -0.014934930950403214</internalNodes>
          <leafValues>-0.36537227034568787 0.08055919408798218</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 461 -0.0026367316022515297</internalNodes>
          <leafValues>0.24858491122722626 -0.12058405578136444</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 459 0.0017299279570579529</internalNodes>
          <leafValues>-0.18594571948051453 0.1742643117904663</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 306 0.009544238448143005</internalNodes>
          <leafValues>-0.12692704796791077 0.21883010864257812</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 284 0.0065783970057964325</internalNodes>
          <leafValues>-0.11631464213132858 0.31006792187690735</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 282 -0.0029343292117118835</internalNodes>
          <leafValues>0.37996572256088257 -0.0754651129245758</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 135 0.10882344841957092</internalNodes>
          <leafValues>-0.21333935856819153 0.14348141849040985</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 53 0.0010322518646717072</internalNodes>
          <leafValues>0.06009361520409584 -0.31767499446868896</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 503 -0.007098197937011719</internalNodes>
          <leafValues>-0.3309684097766876 0.07409758865833282</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 326 -0.12572139501571655</internalNodes>
          <leafValues>0.7006091475486755 -0.03943556919693947</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 395 0.008783463388681412</internalNodes>
          <leafValues>0.05568142607808113 -0.4230315089225769</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 398 0.004748895764350891</internalNodes>
          <leafValues>-0.09716302156448364 0.24622443318367004</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 136 -0.04310040548443794</internalNodes>
          <leafValues>-0.5538007616996765 0.04289646074175835</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 183 -0.01580285280942917</internalNodes>
          <leafValues>0.2736431062221527 -0.08109557628631592</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 543 -0.011600896716117859</internalNodes>
          <leafValues>0.2718952000141144 -0.09433066099882126</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 280 0.0016267374157905579</internalNodes>
          <leafValues>-0.27028197050094604 0.08100978285074234</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 409 -0.006526857614517212</internalNodes>
          <leafValues>0.2624180018901825 -0.08772670477628708</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 407 0.009417697787284851</internalNodes>
          <leafValues>0.055631738156080246 -0.42895352840423584</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 290 0.009349759668111801</internalNodes>
          <leafValues>-0.04490646719932556 0.49697768688201904</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 80 -0.0027036492247134447</internalNodes>
          <leafValues>-0.6115133166313171 0.03942153975367546</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 334 -0.0038267262279987335</internalNodes>
          <leafValues>0.33951669931411743 -0.06913194060325623</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 275 0.007653430104255676</internalNodes>
          <leafValues>0.05717742070555687 -0.42821207642555237</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 263 -0.11840999871492386</internalNodes>
          <leafValues>-0.5576106905937195 0.03818751126527786</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 153 0.0032956209033727646</internalNodes>
          <leafValues>0.054992564022541046 -0.38910382986068726</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 63 0.0034712152555584908</internalNodes>
          <leafValues>0.03510899469256401 -0.5311510562896729</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 288 -0.0038433121517300606</internalNodes>
          <leafValues>0.4437299966812134 -0.05648612231016159</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 213 -0.14282295107841492</internalNodes>
          <leafValues>-0.46377313137054443 0.04757080227136612</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 580 0.0054745981469750404</internalNodes>
          <leafValues>0.02408513054251671 -0.748661458492279</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 396 0.0021141469478607178</internalNodes>
          <leafValues>-0.1269197165966034 0.16381965577602386</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 554 0.03553947061300278</internalNodes>
          <leafValues>0.057659734040498734 -0.42951616644859314</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 312 -0.025645384564995766</internalNodes>
          <leafValues>-0.6504137516021729 0.02636990137398243</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 308 0.0034977570176124573</internalNodes>
          <leafValues>-0.12213438004255295 0.17559728026390076</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 198 -0.02434390038251877</internalNodes>
          <leafValues>-0.4435994029045105 0.05882161483168602</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 8 -0.3459533751010895</internalNodes>
          <leafValues>-0.3722837567329407 0.053415730595588684</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 95 0.048376888036727905</internalNodes>
          <leafValues>-0.09488005936145782 0.24787212908267975</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 245 0.0003257943317294121</internalNodes>
          <leafValues>-0.14747068285942078 0.152044415473938</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 100 -0.131755530834198</internalNodes>
          <leafValues>0.2122480422258377 -0.09554889053106308</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 486 -0.006543244235217571</internalNodes>
          <leafValues>0.45548227429389954 -0.05380930379033089</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 382 -0.01452887523919344</internalNodes>
          <leafValues>0.7743169665336609 -0.02148221805691719</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 560 0.007283926010131836</internalNodes>
          <leafValues>0.07618209719657898 -0.30589792132377625</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 182 0.007827669382095337</internalNodes>
          <leafValues>-0.09754205495119095 0.21314586699008942</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 549 0.005135200917720795</internalNodes>
          <leafValues>-0.10389712452888489 0.20648597180843353</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 502 0.05705171823501587</internalNodes>
          <leafValues>-0.04227200150489807 0.4363801181316376</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 534 -0.003592049703001976</internalNodes>
          <leafValues>-0.5919477939605713 0.03335582837462425</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 293 -0.0010319435968995094</internalNodes>
          <leafValues>0.22041389346122742 -0.09100277721881866</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 233 -0.017155557870864868</internalNodes>
          <leafValues>-0.48426780104637146 0.047032859176397324</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 386 0.003497755154967308</internalNodes>
          <leafValues>0.05057857930660248 -0.3333279490470886</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 532 -0.0026974044740200043</internalNodes>
          <leafValues>0.19392617046833038 -0.09136395156383514</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 140 -0.09818944334983826</internalNodes>
          <leafValues>-0.4061395525932312 0.05326147377490997</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 530 -0.0007927604019641876</internalNodes>
          <leafValues>0.1957799643278122 -0.15096472203731537</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 111 0.006626322865486145</internalNodes>
          <leafValues>-0.21614377200603485 0.10273049771785736</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 569 -0.002857554703950882</internalNodes>
          <leafValues>-0.25417986512184143 0.06909409910440445</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 542 0.005219875834882259</internalNodes>
          <leafValues>0.02412097342312336 -0.7125073671340942</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 537 0.004266262054443359</internalNodes>
          <leafValues>-0.1096583753824234 0.17988663911819458</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 258 -0.005286920815706253</internalNodes>
          <leafValues>0.24558937549591064 -0.07965724170207977</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 216 -0.002369966357946396</internalNodes>
          <leafValues>0.22324559092521667 -0.09830772131681442</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 553 0.0002183467149734497</internalNodes>
          <leafValues>-0.22853873670101166 0.10889649391174316</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 173 -0.0006264820694923401</internalNodes>
          <leafValues>0.1928604245185852 -0.1042744517326355</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 159 -0.0474788099527359</internalNodes>
          <leafValues>-0.34943926334381104 0.05939039960503578</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 295 -0.006210222840309143</internalNodes>
          <leafValues>-0.3441869020462036 0.0538601279258728</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 344 0.08609578013420105</internalNodes>
          <leafValues>0.02099265158176422 -0.7129507660865784</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 490 -0.004926214925944805</internalNodes>
          <leafValues>0.4357201159000397 -0.04530879110097885</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 6 -0.003039740025997162</internalNodes>
          <leafValues>-0.24321775138378143 0.08508450537919998</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 435 -0.011438563466072083</internalNodes>
          <leafValues>0.5764385461807251 -0.03953254595398903</leafValues>
        </_>
        <_>
          <internalNodes>0 -1 127 -0.00892210379242897</internalNodes>
          <leafValues>0.32732707262039185 -0.050776489078998566</leafValues>
        </_>
      </weakClassifiers>
    </_>
  </stages>
  <features>
    <_>
      <rects>
        <_>0 0 2 7 -1.</_>
        <_>1 0 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 2 10 -1.</_>
        <_>0 5 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 8 14 -1.</_>
        <_>0 0 4 7 2.</_>
        <_>4 7 4 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 0 16 5 -1.</_>
        <_>8 0 8 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 1 8 -1.</_>
        <_>0 5 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 2 5 -1.</_>
        <_>1 1 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 4 3 -1.</_>
        <_>2 1 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 16 2 -1.</_>
        <_>0 1 8 1 2.</_>
        <_>8 2 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 1 19 12 -1.</_>
        <_>0 7 19 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 3 8 -1.</_>
        <_>0 6 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 8 12 -1.</_>
        <_>0 2 4 6 2.</_>
        <_>4 8 4 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 2 15 12 -1.</_>
        <_>0 6 15 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 2 10 -1.</_>
        <_>0 8 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 8 6 -1.</_>
        <_>0 3 4 3 2.</_>
        <_>4 6 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 3 12 15 -1.</_>
        <_>4 3 4 15 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 4 1 -1.</_>
        <_>2 4 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 6 9 -1.</_>
        <_>2 4 2 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 6 8 -1.</_>
        <_>0 4 3 4 2.</_>
        <_>3 8 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 6 12 -1.</_>
        <_>3 4 3 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 4 9 16 -1.</_>
        <_>3 4 3 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 8 14 -1.</_>
        <_>4 5 4 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 5 10 11 -1.</_>
        <_>5 5 5 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 3 1 -1.</_>
        <_>1 6 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 9 12 -1.</_>
        <_>3 6 3 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 6 12 14 -1.</_>
        <_>4 6 4 14 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 6 9 -1.</_>
        <_>2 7 2 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 12 11 -1.</_>
        <_>4 7 4 11 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 7 18 8 -1.</_>
        <_>6 7 6 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 6 6 -1.</_>
        <_>2 8 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 9 12 -1.</_>
        <_>3 8 3 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 8 4 -1.</_>
        <_>4 8 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 8 18 10 -1.</_>
        <_>6 8 6 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 2 8 -1.</_>
        <_>1 9 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 6 9 -1.</_>
        <_>2 9 2 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 9 16 8 -1.</_>
        <_>0 13 16 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 10 15 10 -1.</_>
        <_>5 10 5 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 18 2 -1.</_>
        <_>6 11 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 11 18 7 -1.</_>
        <_>6 11 6 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 12 9 8 -1.</_>
        <_>0 16 9 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 14 9 5 -1.</_>
        <_>3 14 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 15 10 4 -1.</_>
        <_>0 15 5 2 2.</_>
        <_>5 17 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 15 14 4 -1.</_>
        <_>0 17 14 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 16 12 4 -1.</_>
        <_>0 16 6 2 2.</_>
        <_>6 18 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 17 3 1 -1.</_>
        <_>1 17 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 18 18 2 -1.</_>
        <_>6 18 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>0 19 12 1 -1.</_>
        <_>6 19 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 0 4 2 -1.</_>
        <_>3 0 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 2 5 -1.</_>
        <_>2 2 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 2 8 -1.</_>
        <_>1 6 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 2 16 18 -1.</_>
        <_>1 8 16 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 1 4 -1.</_>
        <_>1 5 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 8 8 -1.</_>
        <_>1 3 4 4 2.</_>
        <_>5 7 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 3 10 13 -1.</_>
        <_>6 3 5 13 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 2 2 -1.</_>
        <_>2 4 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 4 8 8 -1.</_>
        <_>1 4 4 4 2.</_>
        <_>5 8 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 5 8 15 -1.</_>
        <_>1 10 8 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 9 12 -1.</_>
        <_>4 6 3 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 6 18 10 -1.</_>
        <_>7 6 6 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 8 2 -1.</_>
        <_>5 7 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 7 18 3 -1.</_>
        <_>7 7 6 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 8 18 10 -1.</_>
        <_>7 8 6 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 10 6 6 -1.</_>
        <_>3 10 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 11 13 3 -1.</_>
        <_>1 12 13 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 12 2 2 -1.</_>
        <_>1 13 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 13 5 2 -1.</_>
        <_>1 14 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 14 2 4 -1.</_>
        <_>1 16 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 17 18 3 -1.</_>
        <_>7 17 6 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 18 15 2 -1.</_>
        <_>6 18 5 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>1 18 11 2 -1.</_>
        <_>1 19 11 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 2 4 -1.</_>
        <_>3 0 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 6 1 -1.</_>
        <_>4 0 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 4 2 -1.</_>
        <_>4 0 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 4 4 -1.</_>
        <_>2 2 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 10 3 -1.</_>
        <_>7 0 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 0 13 18 -1.</_>
        <_>2 6 13 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 6 1 -1.</_>
        <_>4 1 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 6 1 -1.</_>
        <_>5 1 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 1 16 1 -1.</_>
        <_>10 1 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 2 15 18 -1.</_>
        <_>2 8 15 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 3 15 9 -1.</_>
        <_>7 3 5 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 4 2 2 -1.</_>
        <_>2 4 1 1 2.</_>
        <_>3 5 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 4 10 -1.</_>
        <_>4 5 2 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 4 10 -1.</_>
        <_>2 10 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 5 4 15 -1.</_>
        <_>2 10 4 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 1 6 -1.</_>
        <_>2 9 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 6 14 1 -1.</_>
        <_>9 6 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 7 3 7 -1.</_>
        <_>3 7 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 9 18 6 -1.</_>
        <_>8 9 6 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 3 6 -1.</_>
        <_>2 13 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 6 6 -1.</_>
        <_>2 13 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 10 12 10 -1.</_>
        <_>2 15 12 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 11 6 6 -1.</_>
        <_>5 11 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>2 17 2 2 -1.</_>
        <_>2 17 1 1 2.</_>
        <_>3 18 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 1 4 -1.</_>
        <_>3 2 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 2 4 -1.</_>
        <_>4 0 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 7 12 -1.</_>
        <_>3 4 7 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 0 10 14 -1.</_>
        <_>3 7 10 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 3 2 -1.</_>
        <_>4 1 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 10 18 -1.</_>
        <_>3 7 10 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 11 9 -1.</_>
        <_>3 4 11 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 1 11 8 -1.</_>
        <_>3 5 11 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 2 9 18 -1.</_>
        <_>3 8 9 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 3 4 8 -1.</_>
        <_>3 3 2 4 2.</_>
        <_>5 7 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 3 9 12 -1.</_>
        <_>6 3 3 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 6 5 -1.</_>
        <_>6 5 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 5 12 15 -1.</_>
        <_>9 5 6 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 4 9 -1.</_>
        <_>5 7 2 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 7 14 12 -1.</_>
        <_>3 11 14 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 8 3 4 -1.</_>
        <_>4 8 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 9 12 11 -1.</_>
        <_>9 9 6 11 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 14 11 6 -1.</_>
        <_>3 17 11 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 14 15 4 -1.</_>
        <_>3 16 15 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 17 12 1 -1.</_>
        <_>9 17 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>3 18 10 2 -1.</_>
        <_>8 18 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 4 8 -1.</_>
        <_>6 0 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 0 5 12 -1.</_>
        <_>4 6 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 2 1 -1.</_>
        <_>5 1 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 3 3 -1.</_>
        <_>5 1 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 1 9 10 -1.</_>
        <_>4 6 9 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 5 9 -1.</_>
        <_>4 5 5 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 6 6 -1.</_>
        <_>4 4 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 14 1 -1.</_>
        <_>11 2 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 2 14 2 -1.</_>
        <_>11 2 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 8 6 -1.</_>
        <_>4 5 8 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 3 9 6 -1.</_>
        <_>4 5 9 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 2 10 -1.</_>
        <_>5 4 1 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 4 8 4 -1.</_>
        <_>4 6 8 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 2 14 -1.</_>
        <_>4 5 1 7 2.</_>
        <_>5 12 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 2 8 -1.</_>
        <_>5 5 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 5 10 10 -1.</_>
        <_>4 5 5 5 2.</_>
        <_>9 10 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 3 5 -1.</_>
        <_>5 6 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 2 6 -1.</_>
        <_>5 6 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 6 5 -1.</_>
        <_>6 6 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 10 10 -1.</_>
        <_>4 6 5 5 2.</_>
        <_>9 11 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 10 12 -1.</_>
        <_>4 6 5 6 2.</_>
        <_>9 12 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 6 16 7 -1.</_>
        <_>12 6 8 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 9 3 -1.</_>
        <_>7 7 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 8 6 -1.</_>
        <_>4 7 4 3 2.</_>
        <_>8 10 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 7 10 10 -1.</_>
        <_>4 7 5 5 2.</_>
        <_>9 12 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 8 6 12 -1.</_>
        <_>4 12 6 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 9 13 9 -1.</_>
        <_>4 12 13 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 9 4 -1.</_>
        <_>7 10 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 10 12 3 -1.</_>
        <_>8 10 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 11 12 3 -1.</_>
        <_>8 11 4 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 14 10 6 -1.</_>
        <_>4 17 10 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 15 4 2 -1.</_>
        <_>4 16 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 16 8 4 -1.</_>
        <_>8 16 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 16 10 4 -1.</_>
        <_>9 16 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 17 10 3 -1.</_>
        <_>9 17 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>4 19 6 1 -1.</_>
        <_>7 19 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 3 1 -1.</_>
        <_>6 0 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 2 3 -1.</_>
        <_>6 0 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 0 9 10 -1.</_>
        <_>5 5 9 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 2 3 -1.</_>
        <_>6 1 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 10 2 -1.</_>
        <_>5 1 5 1 2.</_>
        <_>10 2 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 15 12 -1.</_>
        <_>10 1 5 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 1 9 18 -1.</_>
        <_>5 7 9 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 4 10 -1.</_>
        <_>7 2 2 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 2 15 18 -1.</_>
        <_>5 8 15 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 6 12 -1.</_>
        <_>7 3 2 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 9 12 -1.</_>
        <_>8 3 3 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 6 6 -1.</_>
        <_>5 5 6 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 3 8 8 -1.</_>
        <_>5 7 8 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 4 7 6 -1.</_>
        <_>5 7 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 6 10 -1.</_>
        <_>7 5 2 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 9 9 -1.</_>
        <_>8 5 3 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 10 10 -1.</_>
        <_>5 5 5 5 2.</_>
        <_>10 10 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 5 10 12 -1.</_>
        <_>5 5 5 6 2.</_>
        <_>10 11 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 6 4 -1.</_>
        <_>7 6 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 6 9 9 -1.</_>
        <_>8 6 3 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 3 4 -1.</_>
        <_>6 7 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 6 8 -1.</_>
        <_>5 7 3 4 2.</_>
        <_>8 11 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 7 11 12 -1.</_>
        <_>5 11 11 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 1 3 -1.</_>
        <_>5 9 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 6 3 -1.</_>
        <_>7 8 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 6 7 -1.</_>
        <_>7 8 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 8 12 12 -1.</_>
        <_>5 12 12 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 3 1 -1.</_>
        <_>6 9 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 3 4 -1.</_>
        <_>6 9 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 9 2 8 -1.</_>
        <_>5 9 1 4 2.</_>
        <_>6 13 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 10 9 3 -1.</_>
        <_>5 11 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 13 6 2 -1.</_>
        <_>5 13 3 1 2.</_>
        <_>8 14 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 14 8 4 -1.</_>
        <_>5 14 4 2 2.</_>
        <_>9 16 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>5 15 4 4 -1.</_>
        <_>7 15 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 2 1 -1.</_>
        <_>7 0 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 1 2 -1.</_>
        <_>6 1 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 2 3 -1.</_>
        <_>7 0 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 10 14 -1.</_>
        <_>11 0 5 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 7 12 -1.</_>
        <_>6 6 7 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 14 16 -1.</_>
        <_>6 0 7 8 2.</_>
        <_>13 8 7 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 0 14 16 -1.</_>
        <_>13 0 7 16 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 2 1 -1.</_>
        <_>7 2 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 3 2 -1.</_>
        <_>7 2 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 7 15 -1.</_>
        <_>6 7 7 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 2 8 18 -1.</_>
        <_>6 8 8 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 6 16 -1.</_>
        <_>8 3 2 16 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 9 15 -1.</_>
        <_>9 3 3 15 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 3 10 6 -1.</_>
        <_>11 3 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 6 5 -1.</_>
        <_>8 4 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 4 9 -1.</_>
        <_>8 4 2 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 4 8 15 -1.</_>
        <_>6 9 8 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 2 4 -1.</_>
        <_>6 5 1 2 2.</_>
        <_>7 7 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 3 6 -1.</_>
        <_>7 5 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 5 6 6 -1.</_>
        <_>8 5 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 6 2 6 -1.</_>
        <_>6 6 1 3 2.</_>
        <_>7 9 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 3 2 -1.</_>
        <_>7 7 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 2 3 -1.</_>
        <_>7 7 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 3 4 -1.</_>
        <_>7 7 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 4 3 -1.</_>
        <_>8 7 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 6 3 -1.</_>
        <_>8 7 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 6 4 -1.</_>
        <_>8 7 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 6 5 -1.</_>
        <_>8 7 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 4 6 -1.</_>
        <_>8 7 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 9 13 -1.</_>
        <_>9 7 3 13 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 8 12 -1.</_>
        <_>6 11 8 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 7 11 8 -1.</_>
        <_>6 11 11 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 3 2 -1.</_>
        <_>7 8 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 3 3 -1.</_>
        <_>7 8 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 3 5 -1.</_>
        <_>7 8 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 6 2 -1.</_>
        <_>8 8 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 6 6 -1.</_>
        <_>8 8 2 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 4 7 -1.</_>
        <_>8 8 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 6 7 -1.</_>
        <_>8 8 2 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 6 12 -1.</_>
        <_>8 8 2 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 9 5 -1.</_>
        <_>9 8 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 8 5 12 -1.</_>
        <_>6 12 5 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 9 3 2 -1.</_>
        <_>7 9 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 9 4 2 -1.</_>
        <_>8 9 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 3 2 -1.</_>
        <_>7 10 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 8 3 -1.</_>
        <_>6 11 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 10 10 3 -1.</_>
        <_>6 11 10 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 9 5 -1.</_>
        <_>9 11 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 4 3 -1.</_>
        <_>6 12 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 5 6 -1.</_>
        <_>6 14 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 10 2 -1.</_>
        <_>6 12 10 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 11 11 3 -1.</_>
        <_>6 12 11 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 4 2 -1.</_>
        <_>6 13 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 12 9 8 -1.</_>
        <_>6 16 9 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 13 6 4 -1.</_>
        <_>6 15 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 3 3 -1.</_>
        <_>6 15 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 8 6 -1.</_>
        <_>6 17 8 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 9 6 -1.</_>
        <_>6 17 9 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 14 10 4 -1.</_>
        <_>6 16 10 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 16 6 4 -1.</_>
        <_>6 18 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 16 11 4 -1.</_>
        <_>6 18 11 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 17 2 3 -1.</_>
        <_>6 18 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>6 19 8 1 -1.</_>
        <_>10 19 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 2 4 -1.</_>
        <_>8 0 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 10 2 -1.</_>
        <_>12 0 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 0 12 2 -1.</_>
        <_>7 1 12 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 2 1 -1.</_>
        <_>8 1 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 1 4 10 -1.</_>
        <_>7 6 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 3 6 9 -1.</_>
        <_>9 3 2 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 9 10 -1.</_>
        <_>10 4 3 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 4 12 1 -1.</_>
        <_>13 4 6 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 4 7 -1.</_>
        <_>9 5 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 6 12 -1.</_>
        <_>7 5 3 6 2.</_>
        <_>10 11 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 5 9 15 -1.</_>
        <_>7 10 9 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 3 4 -1.</_>
        <_>8 6 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 3 5 -1.</_>
        <_>8 6 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 3 6 -1.</_>
        <_>8 6 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 2 10 -1.</_>
        <_>7 11 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 4 7 -1.</_>
        <_>9 6 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 6 12 -1.</_>
        <_>7 10 6 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 6 8 12 -1.</_>
        <_>7 10 8 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 3 3 -1.</_>
        <_>8 7 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 2 6 -1.</_>
        <_>7 7 1 3 2.</_>
        <_>8 10 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 4 8 -1.</_>
        <_>9 7 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 3 8 -1.</_>
        <_>7 11 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 4 8 -1.</_>
        <_>7 11 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 7 12 10 -1.</_>
        <_>11 7 4 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 3 1 -1.</_>
        <_>8 8 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 3 2 -1.</_>
        <_>8 8 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 3 3 -1.</_>
        <_>8 8 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 2 6 -1.</_>
        <_>7 8 1 3 2.</_>
        <_>8 11 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 4 3 -1.</_>
        <_>9 8 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 4 5 -1.</_>
        <_>9 8 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 4 6 -1.</_>
        <_>9 8 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 6 12 -1.</_>
        <_>9 8 2 12 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 9 3 -1.</_>
        <_>10 8 3 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 3 12 -1.</_>
        <_>7 14 3 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 8 8 12 -1.</_>
        <_>7 12 8 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 3 1 -1.</_>
        <_>8 9 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 3 2 -1.</_>
        <_>8 9 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 3 3 -1.</_>
        <_>8 9 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 9 4 3 -1.</_>
        <_>9 9 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 3 2 -1.</_>
        <_>8 10 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 10 9 3 -1.</_>
        <_>7 11 9 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 3 1 -1.</_>
        <_>8 11 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 11 6 2 -1.</_>
        <_>7 11 3 1 2.</_>
        <_>10 12 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 6 2 -1.</_>
        <_>7 12 3 1 2.</_>
        <_>10 13 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 4 3 -1.</_>
        <_>7 13 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 12 7 3 -1.</_>
        <_>7 13 7 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 13 1 3 -1.</_>
        <_>7 14 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>7 14 9 6 -1.</_>
        <_>7 17 9 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 4 4 -1.</_>
        <_>8 0 2 2 2.</_>
        <_>10 2 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 5 3 -1.</_>
        <_>8 1 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 5 12 -1.</_>
        <_>8 6 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 0 12 12 -1.</_>
        <_>8 0 6 6 2.</_>
        <_>14 6 6 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 8 3 -1.</_>
        <_>12 1 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 10 10 -1.</_>
        <_>8 1 5 5 2.</_>
        <_>13 6 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 1 12 10 -1.</_>
        <_>8 6 12 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 3 10 -1.</_>
        <_>9 2 1 10 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 12 1 -1.</_>
        <_>12 2 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 10 8 -1.</_>
        <_>8 2 5 4 2.</_>
        <_>13 6 5 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 2 10 10 -1.</_>
        <_>8 2 5 5 2.</_>
        <_>13 7 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 3 6 16 -1.</_>
        <_>8 3 3 8 2.</_>
        <_>11 11 3 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 3 9 -1.</_>
        <_>9 4 1 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 6 2 -1.</_>
        <_>10 4 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 4 12 12 -1.</_>
        <_>8 8 12 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 5 4 9 -1.</_>
        <_>10 5 2 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 3 3 -1.</_>
        <_>9 6 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 12 1 -1.</_>
        <_>12 6 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 4 3 -1.</_>
        <_>8 7 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 6 8 12 -1.</_>
        <_>8 10 8 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 3 3 -1.</_>
        <_>9 7 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 3 4 -1.</_>
        <_>9 7 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 4 4 -1.</_>
        <_>10 7 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 3 8 -1.</_>
        <_>8 11 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 7 6 12 -1.</_>
        <_>8 11 6 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 3 3 -1.</_>
        <_>9 8 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 1 8 -1.</_>
        <_>8 12 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 3 4 -1.</_>
        <_>9 8 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 2 8 -1.</_>
        <_>8 12 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 4 8 -1.</_>
        <_>8 12 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 12 7 -1.</_>
        <_>14 8 6 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 8 12 12 -1.</_>
        <_>14 8 6 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 3 2 -1.</_>
        <_>9 9 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 9 2 8 -1.</_>
        <_>8 13 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 1 3 -1.</_>
        <_>8 12 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 2 3 -1.</_>
        <_>8 12 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 4 4 -1.</_>
        <_>10 11 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 3 3 -1.</_>
        <_>8 12 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 11 6 3 -1.</_>
        <_>8 12 6 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 4 2 -1.</_>
        <_>8 12 2 1 2.</_>
        <_>10 13 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 3 3 -1.</_>
        <_>8 13 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 6 2 -1.</_>
        <_>8 12 3 1 2.</_>
        <_>11 13 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 5 3 -1.</_>
        <_>8 13 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 10 7 -1.</_>
        <_>13 12 5 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 12 11 3 -1.</_>
        <_>8 13 11 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 1 3 -1.</_>
        <_>8 14 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 3 2 -1.</_>
        <_>8 14 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 13 6 2 -1.</_>
        <_>8 13 3 1 2.</_>
        <_>11 14 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 10 6 -1.</_>
        <_>13 14 5 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 14 8 6 -1.</_>
        <_>8 17 8 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 15 12 4 -1.</_>
        <_>8 15 6 2 2.</_>
        <_>14 17 6 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 16 3 4 -1.</_>
        <_>8 18 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 17 3 3 -1.</_>
        <_>9 17 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>8 17 4 3 -1.</_>
        <_>8 18 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 0 3 10 -1.</_>
        <_>9 5 3 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 1 2 10 -1.</_>
        <_>9 1 1 5 2.</_>
        <_>10 6 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 2 6 3 -1.</_>
        <_>12 2 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 2 15 -1.</_>
        <_>10 3 1 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 3 6 3 -1.</_>
        <_>11 3 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 4 8 4 -1.</_>
        <_>9 4 4 2 2.</_>
        <_>13 6 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 5 7 12 -1.</_>
        <_>9 9 7 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 3 2 -1.</_>
        <_>10 7 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 7 3 4 -1.</_>
        <_>10 7 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 3 3 -1.</_>
        <_>10 8 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 2 8 -1.</_>
        <_>9 12 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 8 10 3 -1.</_>
        <_>14 8 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 3 1 -1.</_>
        <_>10 9 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 3 2 -1.</_>
        <_>10 9 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 9 3 3 -1.</_>
        <_>10 9 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 2 3 -1.</_>
        <_>9 11 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 10 5 3 -1.</_>
        <_>9 11 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 2 2 -1.</_>
        <_>9 12 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 2 3 -1.</_>
        <_>9 12 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 4 3 -1.</_>
        <_>9 12 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 11 10 7 -1.</_>
        <_>14 11 5 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 1 3 -1.</_>
        <_>9 13 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 2 3 -1.</_>
        <_>9 13 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 4 2 -1.</_>
        <_>9 12 2 1 2.</_>
        <_>11 13 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 3 3 -1.</_>
        <_>9 13 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 6 2 -1.</_>
        <_>9 12 3 1 2.</_>
        <_>12 13 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 4 3 -1.</_>
        <_>9 13 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 12 8 3 -1.</_>
        <_>9 13 8 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 3 6 -1.</_>
        <_>10 13 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 2 2 -1.</_>
        <_>9 14 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 13 4 2 -1.</_>
        <_>9 13 2 1 2.</_>
        <_>11 14 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 14 4 2 -1.</_>
        <_>9 14 2 1 2.</_>
        <_>11 15 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 14 3 2 -1.</_>
        <_>9 15 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 15 5 2 -1.</_>
        <_>9 16 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 16 4 3 -1.</_>
        <_>11 16 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>9 16 4 4 -1.</_>
        <_>9 18 4 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 1 4 -1.</_>
        <_>10 2 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 2 4 -1.</_>
        <_>10 2 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 6 4 -1.</_>
        <_>12 0 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 3 4 -1.</_>
        <_>10 2 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 5 6 -1.</_>
        <_>10 3 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 7 2 -1.</_>
        <_>10 1 7 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 8 8 -1.</_>
        <_>10 4 8 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 0 9 18 -1.</_>
        <_>10 9 9 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 3 7 -1.</_>
        <_>11 1 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 8 4 -1.</_>
        <_>14 1 4 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 1 5 4 -1.</_>
        <_>10 3 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 2 6 2 -1.</_>
        <_>12 2 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 2 8 -1.</_>
        <_>10 3 1 4 2.</_>
        <_>11 7 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 3 7 -1.</_>
        <_>11 3 1 7 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 6 3 -1.</_>
        <_>12 3 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 10 1 -1.</_>
        <_>15 3 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 3 10 10 -1.</_>
        <_>15 3 5 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 3 3 -1.</_>
        <_>11 4 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 3 4 -1.</_>
        <_>11 4 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 2 16 -1.</_>
        <_>10 4 1 8 2.</_>
        <_>11 12 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 4 10 1 -1.</_>
        <_>15 4 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 2 4 -1.</_>
        <_>10 6 1 2 2.</_>
        <_>11 8 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 2 8 -1.</_>
        <_>10 10 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 6 10 3 -1.</_>
        <_>15 6 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 3 3 -1.</_>
        <_>11 7 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 7 3 4 -1.</_>
        <_>11 7 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 3 2 -1.</_>
        <_>11 8 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 3 3 -1.</_>
        <_>11 8 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 8 8 9 -1.</_>
        <_>14 8 4 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 9 10 9 -1.</_>
        <_>15 9 5 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 3 1 -1.</_>
        <_>11 10 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 10 2 3 -1.</_>
        <_>10 11 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 1 3 -1.</_>
        <_>10 12 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 1 6 -1.</_>
        <_>10 13 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 4 2 -1.</_>
        <_>10 11 2 1 2.</_>
        <_>12 12 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 3 3 -1.</_>
        <_>10 12 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 11 4 3 -1.</_>
        <_>10 12 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 3 8 -1.</_>
        <_>11 12 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 2 3 -1.</_>
        <_>10 13 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 4 2 -1.</_>
        <_>10 12 2 1 2.</_>
        <_>12 13 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 4 7 -1.</_>
        <_>12 12 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 3 3 -1.</_>
        <_>10 13 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 12 6 6 -1.</_>
        <_>10 15 6 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 3 5 -1.</_>
        <_>11 13 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 2 3 -1.</_>
        <_>10 14 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 4 2 -1.</_>
        <_>10 13 2 1 2.</_>
        <_>12 14 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 3 3 -1.</_>
        <_>10 14 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 4 2 -1.</_>
        <_>10 14 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 13 4 3 -1.</_>
        <_>10 14 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 1 2 -1.</_>
        <_>10 15 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 6 2 -1.</_>
        <_>10 14 3 1 2.</_>
        <_>13 15 3 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 14 3 6 -1.</_>
        <_>10 17 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 15 4 2 -1.</_>
        <_>12 15 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 15 4 3 -1.</_>
        <_>12 15 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 17 4 2 -1.</_>
        <_>10 17 2 1 2.</_>
        <_>12 18 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 17 3 3 -1.</_>
        <_>10 18 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 18 3 1 -1.</_>
        <_>11 18 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 18 3 2 -1.</_>
        <_>11 18 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>10 18 2 2 -1.</_>
        <_>10 19 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 6 4 -1.</_>
        <_>13 0 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 5 4 -1.</_>
        <_>11 2 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 0 8 4 -1.</_>
        <_>11 2 8 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 3 8 -1.</_>
        <_>12 1 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 6 4 -1.</_>
        <_>13 1 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 6 5 -1.</_>
        <_>13 1 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 8 3 -1.</_>
        <_>15 1 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 1 8 2 -1.</_>
        <_>11 2 8 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 2 10 -1.</_>
        <_>11 2 1 5 2.</_>
        <_>12 7 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 3 6 -1.</_>
        <_>12 2 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 8 12 -1.</_>
        <_>15 2 4 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 7 18 -1.</_>
        <_>11 11 7 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 2 9 4 -1.</_>
        <_>11 4 9 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 3 4 -1.</_>
        <_>12 3 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 3 8 -1.</_>
        <_>12 3 1 8 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 3 6 1 -1.</_>
        <_>13 3 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 3 4 -1.</_>
        <_>12 4 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 4 1 -1.</_>
        <_>13 4 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 6 2 -1.</_>
        <_>13 4 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 8 3 -1.</_>
        <_>15 4 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 4 8 15 -1.</_>
        <_>11 9 8 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 5 8 7 -1.</_>
        <_>15 5 4 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 7 3 5 -1.</_>
        <_>12 7 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 7 6 10 -1.</_>
        <_>14 7 3 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 8 3 2 -1.</_>
        <_>12 8 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 9 4 3 -1.</_>
        <_>13 9 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 2 2 -1.</_>
        <_>11 10 1 1 2.</_>
        <_>12 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 2 6 -1.</_>
        <_>11 12 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 3 6 -1.</_>
        <_>11 12 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 10 6 3 -1.</_>
        <_>14 10 3 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 11 1 3 -1.</_>
        <_>11 12 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 11 2 3 -1.</_>
        <_>11 12 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 11 4 3 -1.</_>
        <_>11 12 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 11 5 2 -1.</_>
        <_>11 12 5 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 1 3 -1.</_>
        <_>11 13 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 1 6 -1.</_>
        <_>11 14 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 2 2 -1.</_>
        <_>11 13 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 2 3 -1.</_>
        <_>11 13 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 3 3 -1.</_>
        <_>11 13 3 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 4 3 -1.</_>
        <_>11 13 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 12 5 3 -1.</_>
        <_>11 13 5 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 1 3 -1.</_>
        <_>11 14 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 2 2 -1.</_>
        <_>11 14 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 13 2 3 -1.</_>
        <_>11 14 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 14 1 3 -1.</_>
        <_>11 15 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 14 1 6 -1.</_>
        <_>11 17 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 14 2 2 -1.</_>
        <_>11 15 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 14 2 3 -1.</_>
        <_>11 15 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 14 4 3 -1.</_>
        <_>11 15 4 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>11 15 3 5 -1.</_>
        <_>12 15 1 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 7 4 -1.</_>
        <_>12 2 7 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 0 7 6 -1.</_>
        <_>12 3 7 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 1 2 10 -1.</_>
        <_>12 1 1 5 2.</_>
        <_>13 6 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 1 4 10 -1.</_>
        <_>12 1 2 5 2.</_>
        <_>14 6 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 1 8 5 -1.</_>
        <_>16 1 4 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 2 12 -1.</_>
        <_>12 2 1 6 2.</_>
        <_>13 8 1 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 6 2 -1.</_>
        <_>14 2 2 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 4 10 -1.</_>
        <_>12 2 2 5 2.</_>
        <_>14 7 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 4 16 -1.</_>
        <_>12 2 2 8 2.</_>
        <_>14 10 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 3 6 -1.</_>
        <_>12 4 3 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 8 2 -1.</_>
        <_>12 2 4 1 2.</_>
        <_>16 3 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 8 9 -1.</_>
        <_>16 2 4 9 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 5 4 -1.</_>
        <_>12 4 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 2 8 8 -1.</_>
        <_>12 6 8 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 3 1 2 -1.</_>
        <_>12 4 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 3 3 2 -1.</_>
        <_>13 3 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 3 3 4 -1.</_>
        <_>13 3 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 3 4 4 -1.</_>
        <_>14 3 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 3 8 1 -1.</_>
        <_>16 3 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 3 3 -1.</_>
        <_>13 4 1 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 3 4 -1.</_>
        <_>13 4 1 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 2 8 -1.</_>
        <_>12 4 1 4 2.</_>
        <_>13 8 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 2 15 -1.</_>
        <_>13 4 1 15 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 4 5 4 -1.</_>
        <_>12 6 5 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 2 1 -1.</_>
        <_>13 5 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 2 2 -1.</_>
        <_>13 5 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 2 6 -1.</_>
        <_>12 8 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 5 5 6 -1.</_>
        <_>12 8 5 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 6 2 1 -1.</_>
        <_>13 6 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 6 3 1 -1.</_>
        <_>13 6 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 7 4 6 -1.</_>
        <_>14 7 2 6 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 8 2 10 -1.</_>
        <_>13 8 1 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 9 6 4 -1.</_>
        <_>15 9 3 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 10 2 3 -1.</_>
        <_>12 11 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 11 1 2 -1.</_>
        <_>12 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 11 1 3 -1.</_>
        <_>12 12 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 11 2 3 -1.</_>
        <_>12 12 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 1 3 -1.</_>
        <_>12 13 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 12 2 3 -1.</_>
        <_>12 13 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 13 1 6 -1.</_>
        <_>12 15 1 2 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 17 2 2 -1.</_>
        <_>12 18 2 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>12 18 1 2 -1.</_>
        <_>12 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 0 6 4 -1.</_>
        <_>15 0 2 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 1 6 3 -1.</_>
        <_>15 1 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 2 6 3 -1.</_>
        <_>15 2 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 8 4 4 -1.</_>
        <_>15 8 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 12 2 3 -1.</_>
        <_>13 13 2 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 13 4 7 -1.</_>
        <_>15 13 2 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>13 19 3 1 -1.</_>
        <_>14 19 1 1 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 0 6 14 -1.</_>
        <_>14 0 3 7 2.</_>
        <_>17 7 3 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 1 6 3 -1.</_>
        <_>16 1 2 3 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 1 6 16 -1.</_>
        <_>17 1 3 16 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 3 3 12 -1.</_>
        <_>14 7 3 4 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 3 4 2 -1.</_>
        <_>14 4 4 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 6 6 9 -1.</_>
        <_>16 6 2 9 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 8 4 6 -1.</_>
        <_>14 8 2 3 2.</_>
        <_>16 11 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 11 4 3 -1.</_>
        <_>16 11 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>14 15 1 4 -1.</_>
        <_>14 17 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 0 5 18 -1.</_>
        <_>15 6 5 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 1 4 12 -1.</_>
        <_>17 1 2 12 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 2 2 15 -1.</_>
        <_>15 7 2 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 2 3 15 -1.</_>
        <_>15 7 3 5 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>15 10 5 10 -1.</_>
        <_>15 15 5 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 1 4 8 -1.</_>
        <_>18 1 2 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 7 2 3 -1.</_>
        <_>17 7 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 7 2 6 -1.</_>
        <_>16 10 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 9 4 6 -1.</_>
        <_>16 12 4 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 11 4 4 -1.</_>
        <_>16 11 2 2 2.</_>
        <_>18 13 2 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>16 14 4 3 -1.</_>
        <_>18 14 2 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 0 1 18 -1.</_>
        <_>17 6 1 6 3.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 6 2 10 -1.</_>
        <_>18 6 1 10 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 7 2 7 -1.</_>
        <_>18 7 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 8 2 4 -1.</_>
        <_>18 8 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 8 1 8 -1.</_>
        <_>17 12 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 8 2 5 -1.</_>
        <_>18 8 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 10 2 10 -1.</_>
        <_>17 10 1 5 2.</_>
        <_>18 15 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 10 3 4 -1.</_>
        <_>17 12 3 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>17 17 2 2 -1.</_>
        <_>17 17 1 1 2.</_>
        <_>18 18 1 1 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 0 2 14 -1.</_>
        <_>19 0 1 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 0 2 10 -1.</_>
        <_>18 5 2 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 2 2 14 -1.</_>
        <_>19 2 1 14 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 5 2 7 -1.</_>
        <_>19 5 1 7 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 5 2 8 -1.</_>
        <_>19 5 1 8 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 7 2 2 -1.</_>
        <_>19 7 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 7 2 8 -1.</_>
        <_>18 11 2 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 8 2 2 -1.</_>
        <_>19 8 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 8 2 4 -1.</_>
        <_>18 8 1 2 2.</_>
        <_>19 10 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 8 2 8 -1.</_>
        <_>18 8 1 4 2.</_>
        <_>19 12 1 4 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 9 2 4 -1.</_>
        <_>18 9 1 2 2.</_>
        <_>19 11 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 9 2 5 -1.</_>
        <_>19 9 1 5 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 11 2 6 -1.</_>
        <_>18 11 1 3 2.</_>
        <_>19 14 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 13 2 3 -1.</_>
        <_>19 13 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>18 17 2 3 -1.</_>
        <_>19 17 1 3 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
    <_>
      <rects>
        <_>19 11 1 4 -1.</_>
        <_>19 13 1 2 2.</_>
      </rects>
      <tilted>0</tilted>
    </_>
  </features>
</cascade>
</opencv_storage>
