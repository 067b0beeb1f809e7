%YAML:1.0
---
lineloc_building_classifier: 1
feature_set: extended
feature_names: [ chroma_r, chroma_g, chroma_b, edge_density, hough_peak,
    edge_dir_variance, lab_l, lab_a, lab_b, lab_l_std, lab_a_std,
    lab_b_std, gradient_mean, orientation_0, orientation_1,
    orientation_2, orientation_3, orientation_4, orientation_5,
    orientation_6, orientation_7, lbp_0, lbp_1, lbp_2, lbp_3, lbp_4,
    lbp_5, lbp_6, lbp_7, lbp_8, lbp_9, hough_fraction, coherence,
    coarse_gradient, row, lab_l_ctx3, lab_a_ctx3, lab_b_ctx3,
    lab_l_std_ctx3, gradient_mean_ctx3, edge_density_ctx3,
    hough_peak_ctx3, edge_dir_variance_ctx3, orientation_0_ctx3,
    orientation_4_ctx3, lbp_9_ctx3, lbp_8_ctx3, hough_fraction_ctx3,
    coherence_ctx3, coarse_gradient_ctx3, lab_l_ctx9, lab_a_ctx9,
    lab_b_ctx9, lab_l_std_ctx9, gradient_mean_ctx9, edge_density_ctx9,
    hough_peak_ctx9, edge_dir_variance_ctx9, orientation_0_ctx9,
    orientation_4_ctx9, lbp_9_ctx9, lbp_8_ctx9, hough_fraction_ctx9,
    coherence_ctx9, coarse_gradient_ctx9, lab_l_above, lab_a_above,
    lab_b_above, lab_l_std_above, gradient_mean_above, lbp_9_above,
    coherence_above, lab_l_below, lab_a_below, lab_b_below,
    lab_l_std_below, gradient_mean_below, lbp_9_below, coherence_below ]
window: 16
canny_low: 60.
canny_high: 150.
hough_angles: 16
lbp_threshold: 4
normalization:
   offset: [ 3.2490012049674988e-01, 3.8239386677742004e-01,
       2.9270601272583008e-01, 2.8213541954755783e-02,
       1.9838541746139526e-01, 7.8103584051132202e-01,
       2.0670042932033539e-01, -1.9308445975184441e-02,
       2.6326274499297142e-02, 8.3070658147335052e-02,
       1.9807212054729462e-02, 2.5229111313819885e-02,
       2.9128525257110596e+00, 1.8110840022563934e-01,
       1.2808260321617126e-01, 8.2936130464076996e-02,
       1.1541823297739029e-01, 1.4613488316535950e-01,
       8.1039138138294220e-02, 1.2684339284896851e-01,
       1.3843721151351929e-01, 8.4034049510955811e-01,
       3.9826821535825729e-02, 2.3891275748610497e-02,
       5.8714192360639572e-02, 1.6302082687616348e-02,
       3.7343748845160007e-03, 5.0976563943549991e-04,
       1.2994791613891721e-03, 1.3736978871747851e-04,
       1.5244140289723873e-02, 1.7143051326274872e-01,
       4.8639759421348572e-01, 3.0803191661834717e+00,
       5.8248335123062134e-01, 2.1576541662216187e-01,
       -1.8868073821067810e-02, 2.4069352075457573e-02,
       8.1919066607952118e-02, 2.9006645679473877e+00,
       2.7317112311720848e-02, 1.9525897502899170e-01,
       7.8357446193695068e-01, 1.7663295567035675e-01,
       1.4951406419277191e-01, 1.4857204630970955e-02,
       1.2503616744652390e-04, 1.7177183926105499e-01,
       4.8447161912918091e-01, 3.0659601688385010e+00,
       2.3854304850101471e-01, -1.7440227791666985e-02,
       1.7075447365641594e-02, 7.7547244727611542e-02,
       2.8514401912689209e+00, 2.5181669741868973e-02,
       1.8502087891101837e-01, 7.9338783025741577e-01,
       1.7053946852684021e-01, 1.5740308165550232e-01,
       1.3845627196133137e-02, 1.1753272701753303e-04,
       1.6443978250026703e-01, 4.8472157120704651e-01,
       2.9988083839416504e+00, 2.3979040980339050e-01,
       -1.7441812902688980e-02, 1.1885773390531540e-02,
       7.7234834432601929e-02, 2.8412842750549316e+00,
       1.3459671288728714e-02, 4.7636881470680237e-01,
       2.1902844309806824e-01, -1.9522782415151596e-02,
       3.0794532969594002e-02, 7.9522132873535156e-02,
       2.8840892314910889e+00, 1.4021430164575577e-02,
       5.0326883792877197e-01 ]
   scale: [ 2.5838908553123474e-01, 2.0924219489097595e-01,
       2.2207911312580109e-01, 3.0501627922058105e-01,
       4.9278099089860916e-02, 4.2857728898525238e-02,
       9.3030199408531189e-02, 3.6493435502052307e-01,
       2.3832152783870697e-01, 1.5199598670005798e-01,
       1.0579539537429810e+00, 6.6227722167968750e-01,
       1.8423523753881454e-02, 8.8874012231826782e-02,
       1.6898663341999054e-01, 1.7666588723659515e-01,
       1.3656523823738098e-01, 1.2055344879627228e-01,
       1.8483194708824158e-01, 1.7266452312469482e-01,
       9.8686635494232178e-02, 8.8250197470188141e-02,
       3.1810864806175232e-01, 4.3886801600456238e-01,
       2.0582352578639984e-01, 5.1558673381805420e-01,
       1.5688735246658325e+00, 7.1434597969055176e+00,
       2.6997499465942383e+00, 1.5083023071289062e+01,
       5.5245941877365112e-01, 5.5090863257646561e-02,
       4.9886118620634079e-02, 1.4788205735385418e-02,
       6.0621596872806549e-02, 9.8250925540924072e-02,
       4.2297163605690002e-01, 2.5992339849472046e-01,
       2.2773271799087524e-01, 2.3455744609236717e-02,
       4.2866626381874084e-01, 7.0067040622234344e-02,
       6.6103696823120117e-02, 1.3054426014423370e-01,
       1.8487764894962311e-01, 7.2094595432281494e-01,
       2.8846357345581055e+01, 8.4049239754676819e-02,
       8.0838516354560852e-02, 1.8914876505732536e-02,
       1.0624168068170547e-01, 5.4342836141586304e-01,
       2.9846629500389099e-01, 3.3409300446510315e-01,
       3.0033206567168236e-02, 6.1189717054367065e-01,
       9.7981512546539307e-02, 9.7155831754207611e-02,
       1.7977184057235718e-01, 2.7952158451080322e-01,
       9.4133663177490234e-01, 4.0889724731445312e+01,
       1.2300644814968109e-01, 1.1790085583925247e-01,
       2.4248389527201653e-02, 8.6027897894382477e-02,
       4.1698294878005981e-01, 2.2890196740627289e-01,
       2.4576264619827271e-01, 2.4861970916390419e-02,
       7.7843111753463745e-01, 8.1408485770225525e-02,
       9.9179707467556000e-02, 4.2466261982917786e-01,
       2.4429661035537720e-01, 2.3072555661201477e-01,
       2.4269053712487221e-02, 7.4976122379302979e-01,
       7.5004205107688904e-02 ]
platt:
   a: -3.7676537624501059e+00
   b: 7.9231091604036769e-02
threshold: 3.8999998569488525e-01
provenance:
   available_windows: "288000"
   building_class: "1"
   c: "4.000000"
   command: "lineloc train-classifier --images /tmp/simclass/views/images --labels /tmp/simclass/views/labels --building-class 1 --out config/classifier/sim.yaml"
   cv_accuracy: "0.957009"
   cv_balanced_accuracy: "0.964338"
   cv_folds: "5"
   cv_tree_building_rate: "0.029153"
   gamma: "50.000000"
   ignore_class: "11"
   images: "240"
   images_dir: /tmp/simclass/views/images
   labels_dir: /tmp/simclass/views/labels
   seed: "1"
   training_windows: "6000"
   tree_class: "5"
svm:
   format: 3
   svmType: C_SVC
   kernel:
      type: RBF
      gamma: 50.
   C: 4.
   term_criteria: { epsilon:1.0000000000000000e-03, iterations:200000 }
   var_count: 79
   class_count: 2
   class_labels: !!opencv-matrix
      rows: 2
      cols: 1
      dt: i
      data: !!binary |
         MWkgICAgICAgICAgICAgICAgICAgICAgAAAAAAEAAAA=
   sv_total: 963
   support_vectors:
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg4o2DPLg+T7s9JSu8df4MvMArILyiwBk8
         UDgYvAQbiTsletg7bHoEvBaoIz0xl6C7wlrsuwlBL7wCTSu8K0C3POuoMj0yuKS7
         K5k9vF44/rtCNTm8scfrO3i9wroGmcY6h3oevLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GrzY+4w8A46iu3OxJLwh8T68LxRcO32ozjssPUW8yyVMvPzaP7wxJ2C8
         7mVqPNMXJ7zwRL+7kHP4u7NgbLtlimy87XAeu44wV7y0nAa80wwzuvdC/Lkv0625
         cjB2uyHhJrzOOgm8/jatO+/xbbw46ze8f2YqvKd6nbtC9aq7BX/mtxsz3LoeABS8
         WiufPIXOEztm++A7vrsquyeFFbxALuS6fTd3vHwggbw9rFY7pRfJuwQXgjuTNKO7
         U9tLOQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgg0DlPFt0fbx1I/q7df4MvMArILyiwBk8
         84IVvF2kojwF0nE7OM05vPlxObx8ODO8CGGsvDggYLtZwFk8hi/4u6tuIbwdiTs7
         50UAPN3tWDzDptu7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwEvZe8QLDgvNK9gruplSy8xVRcPJRVkDvzKwC8pz8IvLqevLsqM8G7
         hFrBO8MyYLu0i0q8B3DPu7NgbLs/Wp27xzbYu0hEELwz4Gm80UQdPGLe2jsAqhy8
         REIXvGIbTLwMLWG8YIBrPA8m0Lvu8428+scavKd6nbuBbGK8MdJHvJAYCbxm2Bu8
         MeeSPJZQBDyT85a7wQf3u6xmx7t3Sgq8/fRkvEJGATyDUZo5gXAfvGFg77uOhdi7
         PM+7uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXHXrPBX4frxYIQa8df4MvMArILyiwBk8
         5mQPvLYdqDzW+Ys7EzI4vF6cLLxhnS+872WpvGigc7sepyk8kltZuxakeLuqa5a4
         DmkIvHpsLDwLmpg65I1bPO7aJrzEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Gry3CEa8ZSHPvLIdWDgWCDO8OouHPKDkejvmMCK82edEvPzaP7wxJ2C8
         7mVqPIqRrzoB6i68kHP4u7NgbLtlimy8To8OvN96SLy1eHi8c676O5q86TsF+T+8
         XuMFvIpCVrx7hHK8TJx/PC0RlrvFUIC8//oCvKd6nbvsjVq8XsQbvKzz27tu6ye8
         GJqSPEgc7TsINBO81BVWvKxmx7tkapO8s5xOvGWnJTyZoNQ6U4YYvLIaILxaL+O7
         GCxUvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgcUuHO9htVbv+WMG4ppn7POqRCD3xccK8
         ovUPu/lrUrvtjlg7cZDiPBe5eDtQyZw4qce4PIcyxDv+OBg8rRmZPSnVWLx374q8
         FkllvCsunbwewUO8of1cvCE9tTxL0lC5k6odPIIf5Dzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu7MwZDztf2Y8+yLEPIzOBzsnGuy6tbthuzYFRDsg8lc8kCxOPDn0bTyzw9o8
         BSUJvaz3uDxNeqe86rDZu7NgbLt4luk8j/y+PG1dbDxKrfO73Y+Hu2VJzDrDDOm7
         mwK4uy+ihLtZHJa5AWjYu2yqWDz9siq8YoYbvKd6nbsOb3o7a/wZvMW/r7sbDTs7
         1Gmauj0n9Tof6EM857r8O+LpBLwMrgY91PNevCsnjbtVIP06ZcOfuow19jtkzBu7
         TneKuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgiefsOuE3orrWi3u5FsgKO+qDczyY7Aa9
         0sg1u93SyLtNs5Y7WcUXu9aIzrn/1lw89IGYOpTZIrz/C4i8jwU9vMBmUbzWeTu8
         cOlpPTPWLj1mKxW8IMtkuwaZyTzILAk87jq5u6hs0bvb+r+7EqZuu/zqZbuVyQe7
         7T/Nu2PlIT1Dvos8abmwO4zOBztnS8i7I25xuz+2VDo9gO67f4dbuy7QyLvrEUO7
         oPf2u41QxbvwMOi6Ya2wu7NgbLtdeOc7sGD8O/+8FruuDB28fnzEuz0Y8zqELV+8
         c5EwvNNtJbyZwAa8b8lmO1kd07o0S7+7nvQFvKd6nbuL3Wm7j+2OvOWzO7yQk2m7
         E6yZuuaGx7otnmm8jx2ZvCeFFbz4Cma8ZeI2vPWEALy3F5c7xxC1u9IfVzvFGnG7
         nXKHuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgkt5dO7AHNDsR4r67df4MvMArILyiwBk8
         Qf6iu9XFFrzQ9Ag8lh8/u4x/yroUnBM8I7p+Otfb5rr1uN67IuMjvLMeObxBili8
         bg2su3mWmDzQlbk8IMtkuyGbRzy9LNo7fyNRO7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         8IiGuxS8Gry70GY8VfYpO1NVyDv2geu7mNnEu73AVTsVrwG8woSku7drJLxjYCC8
         lSehufvaBTxPU128OloBvLNgbLv5dT470x+5O0kvZ7v0rjq84kMCvJnpYDuv4iC8
         IbxFuzNYqrtqbi8569AQvKT7rbov+hq8cciju6d6nbv21Ak8pUKUu35qDLueNKW7
         NvVUuwsJyzosXT28g+1YvD4OG7z0XUO7tkr2uyo7s7s2aW05jmt9u2Ep5jkn2e27
         auOwPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZJb4um8P1rupTQw8l3mTO/+XDjzsgQe9
         DJfBujsddrpqJo+7vZCtuztNLrww4/G7cVmUu43nCrwN77o9qasbvIi1P7yJS2G8
         kaICvHa+Drxp1x28MscXPEpG/Ltbsw+8h3oevCUacTvb+r+7EqZuu/zqZbuVyQe7
         dfsJvHbMqDwO4bg8REgmOTZ9Rzz6dqG7bm9/u1TMGLpBRcy7sXKOu2X7pDv8MnY8
         ay3tvHzMoju1SZK8HJsLvLNgbLv+4rE8OeWlPKrQ27rM8zK8IFr8u4vaUzvVAQ+8
         K7P9uvlQTbtCqaA6VosRvBcKjrmvTkK89OGXu6d6nbuBfQo8ip5wu/L7NbgFiw+8
         arjxu7nzxzs/kca70EH/umav87tE1VQ8k4HWunY7Pri1NMi7CbVrvNXErLyQPSy8
         o0BivA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVzLrureK77sOYxg8Go4tuxREuDvciga9
         MkGWul6cd7jBIa67g/PMuyzhQLxncfq7NWZ5OCAvPT1Suee6HOwxvM83V7yG+Fm8
         Hoc8vKtlWryTiiS8ehP3O+7aJrzhOee7NgPWuultj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj1gEcc8WEUWPN9nlTymb7o7MW1hupuKxLrlTqy7MqHFuzYmNrtOels7
         wgBwvNZdJj32DHO8UT0lvLNgbLsuyGk8+SxzPBJs77q3mke7ctTKurlFqbiDPzA7
         W1YXOsLt3zsGpYw8QcXQvB5RiDzLgBq74VoovKd6nbveYsc8UKplPFviZTsi7lU6
         8iIDu6nFaTvu+mc8Ta0yPGav87tdqtg8Oo3gO5/rQjvsc6O76Y4iPHlytjvePhy8
         D/+dPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCRjrPLKOfbx0AAe8df4MvMArILyiwBk8
         ub4VvNHVpTy2HYk75Zk8vLOxN7y8MzO8kka4vDD1nbo0UoI8E9Ktu8Z54LtfTRe7
         zS8/u3JfmDzQpuy75I1bPNI2O7xbsw+8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryByVO8M7ycvN9nlTwZbhq8h3yGPCntjDv7VDg7l2OlO/HJmDv8MnY8
         9JWPvO6Z07suez486tF6u7NgbLvtfZU8RLViPPaSsDsMsiO8tUOZu9JcfTyOi6G7
         tiCCO7x0mLuZB3o7CE2Ruzgpg7zp/BA9qAOmu6d6nbtuyt47LTSpPCBHgTuR2FO8
         NdUROzbQ1Tv8Y9271i7Buqxmx7uKDb66urGFN/dgEryRD5k8iT97O//nQTz64I27
         C6XKPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgezAAPJJLCjxCeoC8df4MvMArILyiwBk8
         C86IOxXRqrzzWso8kYLTu1NAsDw3ZAE9bC32uovhebwK9yS8yNQiO0UGyjy7vAY9
         RWueunZliryuU1W8vaN1O84Agzp0wG27T2NUu7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         YaFcORS8Grx2l548O6v6uiURxzxJbyE7A2V2vBWyhTzW/Py7twAWu/zaP7wxJ2C8
         7mVqPMcRrrwlDXE9dQRgurNgbLtlimy8LxINPZrOmrpCe+u7l1N4O59hLjw3rxY7
         sibJO+97nDssqS88s2QovCm7prspyRs9R/Vou6d6nbt0HxM8hj/9POYR3TtMcuq7
         C3ADPF0bjDtrK1g7H3ThO6xmx7vDX808SVBnO4XFxrzA5MY87oUXvGS05rr9BW05
         AZTqPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgLl9FvM3RObyIbbc8df4MvMArILyiwBk8
         2EcKPY/IlDsl2hu9wp4HvGuIQbw09aG70eoVvPQXNLwc+368IHXju+3aoLoEnI47
         vJKxPK8mzjzgzWK7yDNhPNI2O7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grw5UeG6WuYbu+d+DL0iAp08AoMgOnQEuLxFJdc8jPWNPIjvSTsvbDY8
         r3TyvLYVnrzJsIk9y/Hju7NgbLuIc708iRzNPNWEqzzFnds6IPLVuydW2rsurxc8
         U0CIO1llurt2Cjq6VREAvA7LibxeobA8mD4NvKd6nbtoLK477tQpPDehGTwGgOc8
         ErCJO5EqBL2wgOK68gzhOvhyCrz94S08mf0FvOnmmLuwI6I6aJ6FPJXKXjwn2e27
         IGsEPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgrVBEu/bbGbz+ek08u1crPNro9zxWtgC9
         aJZtPLgHpzv5y0y8laVkPfnJTTzDMRs9rEPgPGnSLj15gZS8dSRhvLp/drwiyom8
         qYxTvCB/RjslgjA6N4+NvI7nmjtszoo8XX4QPGfNbT3b+r+7EqZuu/zqZbuVyQe7
         8IiGu6KoED1lGK08ZKXpPNn0xLs1iCQ8An+BOyw6p7vadL4876BSPL5PFTrCSu07
         hmVivGhBizx6vJ68Ji/Fu7NgbLvx0iE8eRVuPLfbZDysMWI7h1ZvOuGb/TlUa4E8
         baHhOx5f6rpVshU7Q1cJvMLBIzw2opm8e9ENvKd6nbuWyAU8i3oFPL9eHDzY8ZS6
         hc+9unbTtDs9D8A8e5k9PEXp3boo95U8wr0ePBkGLDztVKi8idfCPAnxxzzFGnG7
         c2XfPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgAdttvMhBOLz7/sc8Go4tu1KwJjvm3Ai9
         7TIKPfLaejsmTy29MvzPucfa3rsMxx48pRMdPFPXObgUny893aoQPOgehDw61mG8
         2FBQvJnEl7zCnVO8WEyNuiE9tTwGmcY6UU4RvE452jrb+r+7EqZuu/zqZbuVyQe7
         dfsJvIzWDT0X0bI8ruqOPNn0xLvn+9k8vJOXuZoPq7yBnJo8K3uMPPX8MDxKQWY8
         ka3uvI1iDjwEu4u8dCJjOrNgbLtRqKU8maDGPKBjpzyPuOc7dTyku3W2grt1bEA8
         PHLVO4J9l7qFyQs7K9MPvM19ljy32Xy8SoLEu6d6nbs307g7aM6rPAlIJTwrm0k8
         DYLyu4hfn7tgXqI8vid7PMO6hDtAwoI8cDgmPeBmtTuo8Ym80Jt+PB9ZSzyTNKO7
         ZLifPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgk3CSO/KKEbwFFbc7u1crPN+t3jy2Ewa9
         Bp0WPCbcwzv0hLq6DQCtPWw8GzwHi5M87Bz2PK+oJT1q8Yq8O+BkvNPZeLxxv428
         FsxuvFuOqbxwx488mw/Yu/AegruYzfq6dUiXPAdEQDzb+r+7EqZuu/zqZbuVyQe7
         dfsJvDOOAj061so8kHcJPd9nlTwoxAw82QwCPHj3JjsZ4bo9WRIYPU0ZdzzUSAk9
         MLpPvZfcpj0X1Nm8JVBmu7NgbLsVTi490mokPRXbHT0tZ6Q7BImgO1UzpTpQSVs9
         wALePCpwlzzkLbA8iurivGqwNj1ePMG8d7Souqd6nbsiXLo8UIjiPPuZ8TxXYIK7
         xWe0O+migDttp2M9JVjZPFBCsbvTSKs8B7zOO//+Dzw3Voi6MbWSPawtDD0riLi7
         jZakPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgLqqjO3WJGLzKH7c7GoStPO/8kjzM+Ni7
         sfyPPMXq0zuhP6K3Zt2JPWthrTuE5FE8Vy0APUYzxjz9rpy8hBkIvE+GCzxRsIK8
         lj9qvAjEqbyYIns8gkWyvPAegrsGmcY6CZw7PROhkTzb+r+7EqZuu+ub5juVyQe7
         YaFcOVg0KjxOB2c8o6EEPaH1pTwySaA8LgnBO8mqDLuxgjw9Gb0MPeiT+zwZp/o8
         C7bkvOQN+DwRK2C8uIRlPLNgbLvaQMA8xLyVPGsYCj3i+nI75xUjOnfvCztAIlg9
         Brn8PG0C3DwrNtQ8Qu2lvCjusjxnXVC83lMLPMyBNzvLSaE8NJ5oPHAA+zw4LeU7
         nIkru2lLCjtgiW49HTEgPd16xDxgFG88FZ55O+h2yDv0NfW7SDA9PIh+Izzdhsi7
         euRnOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQUP1uin6GLxJtjw85OdlPOqRCD12Rgi9
         KCzlO05hKDtL1Q68KTQ4PT2TgzwBMHw7/VniPK38e7z62oK8J6gZPnTgdrzPcoq8
         HjdpvHrjp7ybL1u8VrjLuavyfrl0wG27W5PTu0nPCj3b+r+7EqZuu/zqZbuVyQe7
         dfsJvDYs/zxFsc48hhD7PAU5xrxdlJE8HtWoO9Dm0LtqHLQ8/4ffO7g5XDujgR48
         r+s4vFEzVrwgYY+8q3oGvLNgbLvRRBY8R+b3OsnQuztRzbc8HpWPPNqlODyCnD88
         mahVO1sgcLsVoc4523Bruxffwrusl5q8LaK1u6d6nbsVXgs7sNCbugSvUjoEGCA9
         msXHOyr+obsIT4U6gb7Tu1WXILyaBUq87D+wurmRFzyjePw5Er4ZvF5RO7yOhdi7
         ChVOvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfdM8PW5OC7wRqPq8df4MvMArILyiwBk8
         dnIKOumn2TzO+AA9FAYKvGw0P7wSCCe8czETvCNfsLvW6qg658XLOjlMijuQpcI6
         G/ETO1lRBDyay7u7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Gryd04C8sidqu3OxJLxJpjW7H9rwPCkk/zx7hzW8OJkLvPzaP7wxJ2C8
         7mVqPMxuBbz+0pC6w10qvLNgbLtlimy8imN8vO8cNrsDjva74foPPYrQCT3aA2G8
         Po0IvFJ0fLx8gpS8WHGkPFzXArxSEW+7PEA8vKd6nbtqs6W8RWDDvKx7F7u5AmS7
         K8v5PK8YAz0oAx68OVa1u1WXILxNwqO83EZwuwo65DwW9ds8c2hEvK/NOryq6Ca8
         Y2WhvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgeiBFPbB/HbxTRf+8df4MvMArILyiwBk8
         0N04uwRg1zxjQ9o8vdDlu/i7RLysAgS8peyfu6HbbzxNHIs8OyAMu5D8QLwTXn28
         0C9lvPpYpbt4etY7+hIjPE7OMrvhOee7vqYrvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxbXS086GExu3OxJLwR37O7eM/jPMIrzzyNk6+7sdVcO4pk7bvrEUO7
         4QuauWnOzTwHAZ+8AISEurNgbLtgIyM725NwPJs4lDuKcdi7UF+/PKuSkjzqNUK8
         +w3Uu3QKTry4ElG8A2UsPIZ33TtRg5G80qXvu6d6nbtXSyu8V2wuvA6so7s2XLq7
         +If1PN/15jzInja7aCgpPEXp3bp6LN07B0LIu62YtTwZjIE8Ymm2u4tAQzoriLi7
         40+NPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgk4A/PcSJIbxxdfO8KcpyOvQNQTwAlAe9
         39zZuweiuTy2o5Y828O9Oioktbun5io8N1pGPLMBET3J/HU7CiENvECPc7wNyoG8
         LXxHvLqL8rulShO7gkWyvMF+/Dxszoo8I4aDPFXeGrvb+r+7EqZuu/zqZbuVyQe7
         fDDEPBHDHj2W0KY803kOPHOxJLzYK3W70gefPCnTdTzAiQW8T17buoxUqruDsxs7
         UGt0vD7E7Dzh95q8dCJjOrNgbLs1Zq08XyKGPMx5fDiL9l+7EiygPIWraTweoQg7
         4fH9uqlrCLxfcyK74PFZufudWzwJ1bG88IX+u6d6nbtcxCA7SJ8Fu2DuL7qiaIW7
         IuOxPOHApjxlN+S7mTMcO3OqXbsqlp48iU+du0yyYTx6oJU7fRbxu1IBn7sriLi7
         NnbTOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgOUw6PVvlCbwUD/e8df4MvMArILyiwBk8
         ODuqu3pWszyHBrU8zxUJvEA5S7wUlRa8wIYwvOQ7BLxBwEq8SXanu2kRD7ypFdM6
         PsrSPPHeszy3nxO7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwlStu6Y8fDu/CVA7x8CfW7l13HPDB9tzzOM0C86mZKvPzaP7wxJ2C8
         7mVqPPXr2ruIRYq7NH4vvLNgbLtlimy8i7F/vPlN07uoSi68B4jzPEI73DyYw4K8
         urxsvFJ0fLx8gpS8WHGkPIGyILxsRXo6Z5BSvKd6nbtqs6W8RBu7vP2t/bulQhy8
         SiXGPFfWqTxvODe8HwEbvGwgJryNYLq8jIUfvGJysjzRMH08pkJFvIBdeLyQPSy8
         AJeWvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgxuCZOwpxD7yWOqw7df4MvMArILyiwBk8
         PXExPa7VDjtViK476jQpvODcM7yQeTK8QB0RvMEEUbuhemc7+qSDu3kRdbsQ+rK7
         KUiXOmIikDzf6Go5U/ZEPLjWqrvEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwdmG68hVYxvNK9grv+6DQ9DDM2Oyl8xjtPiG68pyoWvPzaP7wxJ2C8
         7mVqPEypALt3h427UT0lvLNgbLtlimy8wkOyvNmVK7zwxRc9E/2hO4P55DppCUG7
         sz6auk2P3rtLCQO8FcnKO5/uFrzbMxW7hh4uvKd6nbuu1ge8VfWKvDiz0bqsuBY9
         JjIIOwnJBDxliWy8gaHdu1WXILyqp6q8D+gyPfixRjsHxHg7fP9svDHWI7z46Ra8
         i3XOvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgBYmgvEq/WLyV//w8u1crPOo3rDyU7wi9
         cWQZu3cIMjxXpe28X30HPWILGjyT4gQ8vvjCPLTjfby0Kqa8VvJrvDIQdrxPtMM9
         DtAgvHUFprw8ZFy8CnjBu07OMrsODa+7JlIDPCEPEz3b+r+7EqZuu/zqZbuVyQe7
         dfsJvKiyzDwuttA8rX7JPI8NAbsTnJE8C10FPH+lgbwYcfk8ZG+ePAsiOjxwSF48
         wOrBvExnkLznjAE9OloBvLNgbLvE+Yk8Wj6nPJDkqDw5sgc9lXu7O35WirpvFqQ7
         x4d1O+eFZLubUDG7t1Y2uqvhMbzQv2U579wuvKd6nbu50Se414W7u/RNhztKzrA6
         hiloPEgo07xPBSI9s7GjPAiL3btG/+M8azQpPciXLTur60Q7F9EdvOoZL7sSlRG8
         5FNsuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgb1yFO2DNDbwIYro7df4MvMArILyiwBk8
         AksjPcobszolrnQ77dzju/UzEbwWN8m7nrIlO4izDrzP7IC8sfZKvA8LNLy8t0g9
         hT8jumCCgLprLrS7yEyzO7jWqrsODa+7NgPWuultj7vb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GryHyp88nE81PLIdWDhndvc8A5mWO36Ak7uCEVk8eixAPHZCHzu2XXs7
         RloTvJKlU7wOyAY9HJsLvLNgbLvZgQQ8Ye8NPPssWjxSBwg9kq25O+ZFm7rg3487
         oh9ROy+ihLs8IkW77M0TumJHJ7ymSeA679wuvKd6nbsX6VE5ADTMu9JubjvwmC07
         62hAPKNssryol0E9gLLKPGav87tPo7Y8XqspPZ3dSDvQbGg7inBmvPA5B7wSlRG8
         z62DvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg3ik3Oo0UCLz3lgY8zEa3POVyxTz1dRY6
         zYOlu8nxjjsu57e7YiAqPOGyorvM+0a6FbNaPHIbQzzAt4q8PvBTvE+bLryFuS89
         zwIBvB2gW7wZDj+8IMtku/AegrsqplM74EvsO2MhgTzb+r+7EqZuu/zqZbuVyQe7
         dfsJvGMjYzy8lZK8I0l8PLBhJjwoewm8lGL5Oxi8RbuUDSg8+/UqPK3injtVcy48
         NOWPvIxPwTzcMrA8Ji/Fu7NgbLtWT8M8p0WZPLCwcDwIGri74wS9O8Za3TrmgUM8
         3vyGO4lnrTqCyng7kfcNvHEVkDzDWdc7ewXDu/u5ObvehRs88QdgPICVCDxyeou8
         ieUoPCl1UTsJJlG8tGhLvISpK7xoWf87Mw6qu+mf5Tval4u7JPy9Ost7mTpe3q27
         T767PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZfSnu1w5BryYolY8l3mTO+VyxTzW/Ai9
         uWkku1DbhTr0hhK81NIAvH6zN7xFg/a7glsJu0KDQj0suQO843xIvJtSabxsonG8
         mvFIvAz79LuQUwO8Fm0dPAl/Erxbsw+8geKeu7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj31E8o8u9pkOx7ahDyeyQO8SmqAO64iM7xYG168KctLvBYeN7mrdb07
         hqgJvMbmDD21EBS8NH4vvLNgbLsUC2g88MjyO09YJryqZfu7uXE2O0weGbz0PYS8
         jZacvDMeU7tit+u6TR23uRGdjjw27DS8+BlOvKd6nbs6Tg05s4BmvPFPobzNURS8
         pH6LO3VoCbx3ZBG8c0ZGvFWXILwkJv07ABeruxMyKjsQjSm8u9pyvMIQj7yQPSy8
         /kk+vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgwytjO37OD7xcos87u1crPOXMIT27FQm9
         TAZVPBgmZzvFduS6I89aPca/Ozpf0h88BWm/PLiZGT31rZ68lhtdvOmUdryqTYW8
         d89cvHYtmbz5BJ48IMtkuwl/Erxbsw+8M2PFPKhs0bvb+r+7EqZuu/zqZbuVyQe7
         7T/Nu/D3Oj17I9E8lLHQPN9nlTya1JU8BwEPOzCZ9LqU0YE83Z62ujYmNrsVlwY8
         nMz3ux3eKTxxvUu8w10qvLNgbLugykE8oqUwu7M/nbpkmZk8h68DO1melzlDi8W7
         6URnvIbVNrzuMAO8YwMZPJaMhDvcn2+8WKlKvKd6nbuxcPa7QSrbvIaBf7xeY2g8
         UMrTOvbyXjpCepY8mclvuVWXILxPG2m73YWRPADBETvy7IC7xsZ/PJJ/1LqQPSy8
         0nG3uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/DAtu8Qv+Lt46yg8mdyku1j/bLsIyTq8
         0GFdOvrFHDpyN9W7gOSguz8lU7pp0xs8TAeIuyHP3TtiGuW7EOKVuzyGWzhm15g7
         jjy+u9toiTquZRK7ehP3Owl/Ery9LNo7yOvtu7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvJKA3zwOhUy8mQHhOWKDtjxDpOY7HI0hOUaNTLownYQ8tEQePDxcCTzFDoc8
         uxacvFopODxZh1w8EkkUu7NgbLvLTc88I4wUPMiQVjxAsUY77QFNOw6z2joNQK48
         p3ZWPG1/BjxxbHw8ut3OvCCRPD0LjR28+nxqu6d6nbsixwc922jjPMq6jDyzK0A8
         BVOGuW4g3DqZOhc9WeNtPEXp3bp09Ow7BBBGPA7Lwzu795C7l32gPLIPUTyQPSy8
         dyK+uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgFTp1u/GYG7y71Vk8gWJSPOqDczyBqrO8
         ij+UPIB/7Tr0UUy84L9SPV/9/zntuK88mBPXPBHC5Tk2Y5K8DTVavOWu8Lv+VUW8
         htRPvOLaf7yIpkU97zYZvIpfZDvp/6E7JlIDPCIgwzzb+r+7EqZuu1ULkDyVyQe7
         ykf/ur5sdjz1lqc8AwPtPLBhJjxuNGk8MHatO9mc2LuJYHc9C28EPTMfgDwfwN48
         tn8IvUmjYbw1Zfw8ugszu7NgbLvZ7hA9LFmcPDTeBz1r5ds7aNhCu9bKEDuvVTw9
         wtbQPJNcsjw+R708BtuxvPGdobxfo708aEeXO6d6nbuitMA8Ro9qPKAF2zzqF3O8
         MFkmPBwZMjt7ckE8rPumOoSpK7yZTnU8Ut7mPCQIWztsEpC7bnY1PbET/Dz9BW05
         Id+4Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVoDSOr0QE7z7eAU84I7UPPQNQTxuP4e7
         uuYcPYeQDztAuGK73lBJPeX3PDyoOAQ9CycgPSb63zy7UGC8x/vsu7fstTy3sju8
         Lmo+vL9pl7wXwQa8LzfDvAX3WzwODa+7c/PRO2Nmhz3OH3w9d8LGPARqHj2VyQe7
         fZdXPKqLfDueltG7Wp4ZPd9nlTyJpKo8z0EsvEh2CjyKlJA9YTsxPaMk4DwxTgM9
         GOOmvPaFKjyyS0U7g+JLPAQJEjzimqQ8SVcQPITdKj3HP4s8Vm/0vLu0yDxgtF89
         WbQRPVBgBj1H7dA8q16LvGySmDuSx288C1tNPAtr+zuHFHg8nap7PG7WBj2g5ew6
         O3o8vVUkzzxep/w8ErwNPafcDzzSzrG754Y/PI7Eybzmk/w8oKeQPB3ACjyQtt65
         OzeGPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg0HatOw7UhLsmxoG5acGjPO/8kjxK7qO6
         ykxxPIXWzLt090U8Y2xsPaA5Dz2hZkI9lBwePawRqzzY1Sy8/aA8vLxqNTwjM767
         Z6r1u5hcTbxbmS+7lkfivFafwzu9LNo7nEMhPdKf0zzZO0082KxVPVULkDyVyQe7
         gOAQPFy+Nzw8ZlC7qsIUPaH1pTytwaw8iQlWvN5FmTwGTFQ9YOXnPEgImjxS+Z48
         shoYvKTXGzwqBMA8iL4dPAQJEjxjNyQ8t5NIPCnY3DxF2208WKEKvftf6Tzq6FM9
         CY8IPXvX0TzQXr4804GGvEOXezvyMIM8vmhRPJ9LPDzlK3E8xpZ/PGkc/Dxt4iU8
         +nMIvXranDxmM1c9nAYmPSMymDxd2QG54RHkO0G0BL0O7SU9UuhRvFJBELzdhsi7
         yGXAPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgYsngO1ERGro5wqy7u1crPN+t3jxEvAe9
         iF6YPNSYhry/7b88bP4YPT9q3Twf1h8960+2PJhEf7zxype8akVGvLIlgD3V9r08
         tu0vvJtFoLwbNEu8sZSfu47nmjsODa+7LeqCO+ltj7vb+r+7EqZuu/zqZbuVyQe7
         O97VPDOOAj2qx8w8qqO8PKH1pTyg5Vg8R5CAu2N7cDwEsAQ9Y8OwPAIhoDy9OBs9
         v4IkvQevULxsnGM8qkewPLNgbLv2TjQ9ffXlPJcssjw+e2g8IXIOvMIRTTyeFkc9
         nnYFPUqZCj2cfhc9X/vzvOo8hLwtn9o71/GhPJrNFLsd+g49Aj6SPBOIAT1EyrM8
         3gqyO1gzozuSQ3E9E3UTPQLlYjyRDlY8E8YEuQacgjnFFFE70S8wOyfTMjzVoWM8
         9aG1PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgKddOOcv3NLziSj08dCppPeXMIT38/bI7
         Y8ROPIpvIzxb8DK8k64YPdKbFj3Zb+48Vg8PPWM3MLyiQY687lgkvMVCBD14apE8
         95sevEqCjLxJGZ07gkWyvLjWqruYzfq6WMwQPahEHzx+0TA9d8LGPEUAkD1212g9
         gOAQPE6v1zvHYCs8pEcEPStGBTxbcNs8Ie26O91NbLzuEZY8mOO1PPKzJz1nteo8
         mJj+O/t+RbzpO588WdSJPNkSCz00llw7VVccPEvDtzyP6+g8dYSAO4hqorx9M4c8
         8NWmPC6T/Dykl6g8PFjBOmTxhrwwCvs8qE2KPPsX2zyZMRo7LuSyPEwopzxw8Qs9
         ALiBO1tkwbxH4IS7KC2iOxWGR7uum/48U5B9PJOd5juA7ia8jzqkPKIp5jwjx+k8
         bbS+uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgpqzzPOhD+Lvjjo+8df4MvMArILyiwBk8
         lpNUvMHZMTy+CCY7lJoevPcqJbzzjyG8En7tu6lqLrvzyY08nBBGuia9MTro4Gu7
         YHMZOwtsVLuIoXC7/+dVPLaST7zEySu8vqYrvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GrxfIV28MjDMu7BhJjztyW+8FDdJPI4jZzuu+za8jAYSu/zaP7wxJ2C8
         7mVqPMD9V7sfE0W7Ji/Fu7NgbLtlimy89HqtvBdoUTjw+hk8+SQNPMO8hDpmYVs8
         dn6RPForTjwPBlo8ipiHvItt9LrGnCY8o4cCPKd6nbtf7II83b9sPN9vmjw1Lws8
         y9cMPHLTCrwqmtM8I6GOPFo9G7vaooc80c03vMLBGzy1G6Q7HvkUOxESNzzyxQ47
         lrBmuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg078cupIZKbzs5Ds8QPYfPdro9zw4gsu7
         sAqSPCBe7DtdLTO8wPLbPLEDFj0h0/E87rvJPIfu+zuUUHC87jVyuhctEjxa64I8
         EBpRvG1WmbyPA8G6f84vvNI2O7x0wG27M2PFPOltj7tjtxc9EqZuu/zqZbuVyQe7
         /dSgPPecCjz25hm86l7FPLeYaDyBC1k8fh0YPJmcQ7z3Hgc987oMPVTFlT1bGj09
         19KWu1rGdTu14Zw8BeofPdkSCz3YtiY8yGjgu22k8jwjHQI8odwyuyKsHbod1wY9
         qYYMPUiSiD1pFGc96BaAvIvjZrqTaLM8n7ASPc9m+zz39to81T+hO2voBD0W7Sc7
         lEVsOzknZ7uXuyY9F7IUPcXV+zzrE+C6jVpSPOKBQjwbv1O82rSZPEmC/DzyMUo9
         vbxWvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2Oi8PKZNI7x/Zxe8QPYfPeVyxTy2kVq8
         8Iy0OkrnhTzGWk08qNdxPP8fJj2KMYU8c4u1PFCmjjwj6Yo8xxj5uyQlOLtbg0+8
         lp8DvARQYLx2Hfu5/9qYvM4Agzqh2Zg8bVtSPEnPCj0j0pg8EqZuu+ub5juVyQe7
         fZdXPCj3ujuSLp47X6OkPB7ahDyzTo+5Ap1KPKo6djwtEdY7wbmCPNHm0DzWK348
         VVA2vEH61TyCOTi8ZSNWPLNgbLsXXsw75NPlOQaqgjwUQKO4ejYRvIQmvTyozkQ8
         0TqhPBx5oDz+dmA84B9NvDHGCzuozZM8dwolPKd6nbstN1882bhZPCREmzxE5AW7
         4mw8PD0xfjykdbU7jLOYPGpbijxeluy6+KFYO/GGEDssvF48wCRpO+HcBzwmW6c7
         1YyJPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgO/IIO2ZWFLwwAwA8fQnBPOqDczwchIK8
         E1UnPWwe6TqkTg+7ZXzoPAgrQ7v33T48eUIEPVQ4JbxyZk687kgrvAVd9bvUP/W7
         dxncu8A29LveUDM9+uB+vGdXgjx0wG27geKeu6jOKz2Y60k9OvyjPVULkDzEFe09
         /zs0PO5o4TsOFwE8tHz3PN9nlTybgAQ90v5JuPaMDTpVk2A9CGUePaNgzzyNvOI8
         j2LRvNPLZbytnqs8URwEPNkSCz0WNr48p0dUPMQqFz2mb6w8nrSmvL5meDwphC09
         A4z/POoe5zxOP6Q8OldZvIt8qrzddgs9pxBiPIGjqTt8bk48V8/DPEhw5jxLyAU9
         vooAu7d3U7vrjwc99+H2PLxJUjyfikw843AfPA/klryxKa88ME6zPOWJMTzFGnG7
         /970PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgImiOPDaTJbxFHYq7VXmGPO/8kjzVm828
         +VQKPLHnnzycqGA865pBPTA3KzwccD09EFQBPS4ORrsDlJm835NWvISfcLzmSlW8
         R4oPuyLTaTxpDhM9CK0YvWdXgjwUKPs8L+sGPZCNZT3aX405d8LGPOub5juVyQe7
         /PJ6PP8YaDxCt688o/H1PDZ9RzzFB0s8NP9fPKev3joWvf88+hKwPBu+hzwvbDY8
         xqhOvI14qzmanis7wPf9OxuVrzxdQDo8XBhZPAkErDyfjDM8IGiuOiQujLra9hc9
         7e7NPCz7gjy6hXU80A1xvDtShryVvfA720MKPPz3STtrWm48HWhhPLabyDxo97Y8
         cjpFPCVD9btbr4081/yOPHiuQTx9I808kAfDOyChKTugDDE6MI9fPfQMID2DJIc8
         ichyug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfoEZPOYsHLzLSQc7df4MvMArILyiwBk8
         xRaHvFIP/DuFpqi7OY1BvC4JTLzP2Ey8m03AvG8VTbmz7hE8WSz7uyrCKbyV7KY5
         Q0v7u6fQ3jwQcqG7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grz18IS8QLDgvCURxzx5SVO857JoOsddqzvqC1c8LqEmtcKPyTs10Mw8
         MlXsvLMJhDygsnK85AoJvLNgbLue7QI9sw2TPBXHBjvoPXI6S9KmvPLRvDx6EgA9
         Z4yEPKyklTwBOow8fzfcu5SZ0bs2rGo8/wamuqWupLp35js8Ye6GPNtqdzwXi0y8
         3OT6OuKAnTsuUMg8r8MZPM3Oc7u8pow8zW5cvDdL0zrLGUk7DdhiPEu2sDmOhdi7
         sKdQPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgX3koPNcgx7sSghy7df4MvMArILyiwBk8
         ogmAvCbcwzszaUq7PND2u6Nu47tSqdW74prfu+2LJ7wcEii8xZNFvFJZAz050us8
         I4AavHziLbzzUT286XvgO7aST7zEySu8fyNRO+ltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grxpw7k8Kth0u9K9grt1toC8wv9jOoe9bDpptEy80m+IvPzaP7wxJ2C8
         7mVqPOiaG7wx3q08w10qvLNgbLtlimy8Vfu2O5ovYrz6To+8Lr2lu4PpSTsD6m28
         hkFMvIbVNryUDze8Ra00PCKkjrv6Vk48t6EsvKd6nbv4YBi8IYkLNwPF8rvrEIC8
         9fmXu81puzuMBCe8NmPtu1WXILwlrKA7tXOVvB62Cjz80LK75IGKvOUo7LyQPSy8
         B/y0vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg0YoiPMAw3LsQ0La6df4MvMArILyiwBk8
         wkl1vGKCxzulij2753EBvJdatbsCCNC7bFgDvPxFfTztqgK8L9ISvN3vFrzsUkO8
         f+ZhvJhSXLsOE5U8kJi+O0pG/Lt0wG27NgPWurS1Cbzb+r+7EqZuu/zqZbuVyQe7
         ykf/uhS8GryvBHI86mn3u48NAbsYdli8nx/qOiimDbvH8Ay8yz4AvIxUqrs9L+E5
         BFaLu25O4zpQ5ZM8OloBvLNgbLtWeig8zxGEPKn2p7uzN0W8aBu+uQhEzLqTKZe7
         kQKYu9A+rbu0Waa6CzOiOkl5xDjPuSs8//oCvKd6nbuWhhA7G2IFPKtDr7k41IC8
         os9Wu8PLqDv6ECO8kQK9uz4OG7wqJj88GY8wvFS14Tukt0a8M5BWu4XDpLuTc0a7
         sxjKOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgxExoOj2XwzsHjOi7FsgKO/+XDjwS66K8
         PA00vBn21bux9Ts7A54FupcgArtNngY88MiRO+DrBbzGtgm81nnvOyiNGj1c5k88
         +p4YvLELirxTZFe8tMCdOYGO07t0wG27mUKdO7gGt7naX405EqZuu+ub5juVyQe7
         YaFcOZKA3zxmGB08WFHSO48NAbt2R1m7/sJ4uz1y7rvZaXQ7IkioO2KWxDr8MnY8
         lmmwvB1Hr7uE2Zo86rDZu7NgbLvRRgY9fSSkPO0hETzDtZK7LuQEOuT8p7vmVXK6
         9R8eOZNNjrvN8w46QdgZu6Iy97tlkYk8ewXDu6d6nbvfObg7Ejd3PDBYjjv/AoK8
         lcmGuxEjrjsLMTS81/Sgu/hyCrwHmc877xhuPCqVnDvha7i8wh6PObV4bjwzo7e6
         dvSXPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAglmOYOTCkEbzCexY8u1crPNro9zyai328
         B4RivPce2js9c9C7Tk0EOwwcNLs5Jk44dmXwOzEjrjwpVGW8xPo6vPe+a7wcIfq7
         upFrPApKgrs6XA87If2Iu/AegrvILAk8k6odPKhs0bvZO008EqZuu/zqZbuVyQe7
         YaFcOaKoED2Wn/s7kLASPFNVyDuMmle8rNxoOw051Ls+zse7fdq2u8/WQzv3g607
         pasCOfX7ETz4Qb672KmHu7NgbLuq5XI7mZM/uphQcbsOuEm8ZbEiOwZvaLvVQT67
         CPAfu8+Ih7svUMA4OJPmuoZjTzz9cwO89lxou6d6nbs0ipk7N/myuBvoLrrpaDa8
         XTHBO8uP5rsFtT+7uOqFu7hhMbszjhE8SZGIvFONiLo1TgO7dDYzvMLi27uQtt65
         q21UvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQnErPFAPG7wNx4k6df4MvMArILyiwBk8
         YmCDvFKS8jttY4+7I5dCvPxHY7xXFky85AW6vLmRdztoMz48B8uzu0VN5LsDaKe7
         Tx7Ru1DRgzym25K7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxfVEG8mdG6vLBhJjzVW4284Qu5O4aeRbs2V3O8rbuovPzaP7wxJ2C8
         7mVqPHX7/jqZ/Qi8OloBvLNgbLtlimy8f16nvDXQrrx3gHy87dnhOu+lq7pJIMC7
         JkObu/x0Zrs8n4i6HiMSO/46hjz0zju8v88yu6d6nbsPM0u69cmCu+kOZbs8CYm8
         hcjWO8dFm7q8Kie85/mGvPhyCrzf1Ya72xyHvIQZ8DurV9u77KIGvJ9SibxglgG8
         w9d3vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgAZFQPI78k7lyWS68df4MvMArILyiwBk8
         wOkcvItbdDowbtk7FRIVvPsmMz2xh3G7C86/u3n29jsfke63TOlXPNlQFzsyOoG7
         n4ofvNUYKLzsikq7N7WcO6vyfrkqplM77jq5u7S1CbzaX405EqZuu/zqZbuVyQe7
         dfsJvBS8Grxbaua7qiyUuzZ9RzwO81+8YQLAu5NInjs0Rxa84SIqu/zaP7wxJ2C8
         7mVqPBnHsDxPb4a8nUw9u7NgbLtlimy8kxWHPJfhTDkvwJa8ZTRpu9WFlDvrgIC8
         NK1ZvCpNcrzqgIe8lviGPO6BFTxIfdq7FSMOvKd6nbv74Ge8R5w2uz+5PrzfJmO8
         8baXvK3GGDzjbLS7s0IYu+LpBLyKPTw8s+RkvBtHVjzmimw58a1DvJBcSbzGipi7
         q6lIPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgWoDjPDgNcryQKQa8df4MvMArILyiwBk8
         bjYcvAnkmzzw6W87Kr4evN8QkLpcCy+8jq61u6+xED3PPde4Zj8hvFAYJLyxTWK8
         fvBAvPjBBrzCgIe7MscXPNI2O7xbsw+8FIqEu+ltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grxng7c8Kth0u7eYaDyr42K8o0TMO0AGJzumWze8RKDPu/zaP7wxJ2C8
         7mVqPIN/wjw4bIO8JVBmu7NgbLtlimy8G4+bPD5NYrvuI4y8zjJVuwnYsDtUhFe8
         hpg2vPuUL7x60jW8K8VFPILiBDw3rVS63ucLvKd6nbufoyS8fYSvuabfK7zaO168
         aaR+vESqFjxgeOC7e5cMuwiL3bu1Rlc8pyBivIhCizwrdc+5JpI7vHh+S7wSlRG8
         qYfSOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg69YePHgGEbwIO4s6df4MvMArILyiwBk8
         88OBvHha6DuCS5G7hb1BvEfCS7xJrEu8sc25vESawrtNHIs8iKefu9D0Kbuy3hi7
         xbqQu8oBVDwmG/O6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwlJaq8Apy3vB7ahDykapK8v2sGPIDiibtG2oy8TxjdvPzaP7wxJ2C8
         7mVqPFIyCTykpty7NH4vvLNgbLtlimy88g9avF2yzrzCnHu887p2uvDirDueRPS7
         Hf8NvArombsZ0We7KiWCOzjLKjyHiF67Ylicu6d6nbtAwoi7r70aO2mkDbyhj468
         fcnbOykb37ld6G28jnmsvISpK7yjhCi5vkiYvPHLCzz56by75JWLvDTa9LyQPSy8
         /eWzvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/7q+PP4obryPK5a7JfLyu5Zr27uiwBk8
         3jQsvErnhTyxXBU67RLHui83yTqsxeS5heE7PEPmtjwjRia8PXPMu1MUazux2CY7
         0jNnvFZ3XbyKJJ27mygqvHi9wrrp/6E7TvnLPCUacTvb+r+7EqZuu/zqZbuVyQe7
         7T/Nu/D3Oj02X6K77FJLPKH1pTzbOfS7XdTFO6I6sTvrxrE7SWxbPMKPyTvJiBY8
         Hgmqu3SH9DzwYvY7q3oGvLNgbLuA1os8EWV+PNOyVDwUiTC8fquQuxxmbDzzSrK6
         AD3PO3hUxDntN6c725/4u21XgDzzyZA8KHKyu6d6nbvW0y081FTBPEfZ1zt7pXC8
         Dk16uxgoiTtwia+7ogJ3O38Zs7mi/WI80RyqO0Xlpbwh1eM8ZKJLPNT9cDzTQAS8
         0phQPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg81QbPCdxDbyE7IQ6mdykuwyeDLrUswa9
         we+AvLQA7DsYw4e7lTsVvDyfFLxWr/67IRy4u/okPD0jk5o7AqxYvDgLZbzhIHi8
         csNvvOM9aLyMYQK8Fm0dPO7aJrzhOee7W5PTu+ltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj11/sM8BRz6OyURxzwsFzO7MrMLvHAzjTyENnQ8F62TPOshsDxARQ09
         sQoVveyaJz37CKU54RwgvLNgbLvb1y096dKsPLn9oTwM/Ay8X/OeOA/FfzwDv1A6
         nZUZPC3/xzvFZmc8hABivHrx2DyiBKg8mufcu6d6nbv7tZs8I6HlPPsWIDwinRi8
         A03JO4RM3DuCeD08aph0PMQLkLuqe5A8K9IguzlpabzaV748N0YIPB/vLDyQPSy8
         FeYHPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgzPM6PB1UFrwIoZC4df4MvMArILyiwBk8
         mjyGvNtF6zuxlZW71OA/vDUPULyTeki8au++vLTFKjtcHNk8eUEEvIUpnrvDi4C7
         Yvj9u09wvDsHzM67rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwMDTS8mZTIvCURxzwkdlu8nOsYOxrAEju07Ts7dVRDvP8QEzuDsxs7
         khz6Ol7niTzCmCS7is0nvLNgbLvtfp26CSeLvKA3XryGHmK8lpBnO74n6DvG1p67
         IRwPvG1u37oU3AM7bRoKu5xuezydiuc7lLb/u6d6nbsmbnQ774yeO5GaJrz+YHm8
         E2wHPG4g3DrQB9a7vmNpvD4OG7x922e8bE5ovOdenDqAniQ7J6JmO3XPY7yQPSy8
         QiR3uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgTFLhPGsDfbzej+27df4MvMArILyiwBk8
         uakSvEelozwnzV07ll44vDO5PLwOESq8PNywvM+9JLugmKQ7m8eiu7O6wLrI5B46
         p33DObY6mjzASv67rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxrTpS8OizOvNn0xLvBTii8Ydx2PLL/gDsoSxO85psVvPzaP7wxJ2C8
         7mVqPNBX0bqDvyu76rDZu7NgbLtlimy8wOPqu3KmCrwhGk285dIGO0JKJzvz3HW7
         uEj5uuWBFLzv3eW7yfeRO27bJbyA0Lq7k9uau6d6nbtqCBm7mEZgO0vGhTr8UmK8
         bfoBPPOKqzsLus67tLiHOXjKBDxMNZM8iugzvK4pFTxZnlY7SicBvJq+kruTNKO7
         p5efOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgGapUPD2907pRsBq8df4MvMArILyiwBk8
         SlMbvKhB9jrmo7s7WVi3u+x6FD1ex4O7k9svu+fXJrzPRAO8CIkQvAjeC7zA62+7
         G0AqPR7ckTxjARa7sizcOnSHCjwyQyU8UU4RvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         ykf/uhS8GrxI8QE8ouCLulNVyDurYEC8s3CjOte+Xzs188y7+UPrOv6V+bv8fAC8
         Sd9BPPWb0bucZJG7dCJjOrNgbLsOFRm8fgP6usKgMjt7gVq8LQTHudIcmjuB8Re8
         rn/luWB+4LudEZm7lpYsO/oZjrvF/1y8pQS/uvu5ObtCP/m6sijDu7rA1rmuoyK8
         hX1tPAsCZjve/Xm7DxKIu8QLkLsG9V87o/90vMVaH7yvcPQ6ZKXOu6UfDzxasZw7
         2LhpvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg921qOuXyAbtWGa86zEa3POqDczzUDIS7
         nNUUvPOAxboN3du5zRTPO44RmbnwqQw7me19POmLLDyoB4e85hM9vAapW7udfcc8
         Zlavu6tGibxmaze6RbyKvI7nmjvp/6E71+fsPCUacTvaX405d8LGPPzqZbuVyQe7
         gOAQPHD79TsLmYS8qEBiPB7ahDyRC/S7IWxuu4RzfDqdFua4cR/QOwyaGDyjgR48
         0Xs9vGBSeTzoDiG76tF6u7NgbLtSECY8cEDQO8GUITzIX6C79+mRu8BXXzv1hNU6
         GQSiO4rQkjtIy1c8mY2LvI3PJDvT+F47tsXgu6d6nbtA+Yw84INWPHNm0Tv5imO8
         /IX6u9GIAjymi+67oaSzOxWGR7vTc6W8l894ODZJWTuAUMi7LoROPLRvejxG6wa8
         j7LMPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6DQ+OfJ//bu7+AM89dbxPOVyxTwVEwe9
         vBXduwNIWTv2x5u7B9IePGRYvLtdW9G74iB4PPiPOz2Jn368FhpmvBKLfbz6fI28
         3U5tvBqalLyglhs8JusNvE7OMrvhOee7DRT6PFXeGrvb+r+7EqZuu/zqZbuVyQe7
         dfsJvH2JGzwip8o8ppF5PN9nlTxTZIe7Mc8BuGv1P7uTEMM7peRTPLz9tjxnteo8
         v/D4vDvZrjySWB88Q+66u7NgbLtgSuw81FmTPP2nhDyGen67SeF0u5BpNjsy+Uk7
         zvOvO4LJ0TuWSIQ81s+mvOgpDzt5PLw7laDqu6d6nbuKQKo8hLiEPHok5DtVyTy8
         mVjgu1LX2zv/RsW5SkkZPEXp3br78Cm817XZOotFjTrg+ke7Q31IPHVdTjyTNKO7
         flLRPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg9FwjPGSfJLwGQwk7BjyQPN+t3jzTWAa9
         C4LVPF5IijxKCSs8AtxpPXKKBD1pCkU9Tqz/PC8pfbylL6a8PgJhvCYmcbxJMPo7
         Hef3PVtwlLzucli8JusNvM4AgzpL0lC5h3oevCEPEz3b+r+72KxVPeub5jt212g9
         nEoOPXbMqDzaEMg8gs77PIlU57xqfvM8IneWPKytGDz4DJg8ZCIdPEv53DoOWd07
         8feWvEZugLyrCui5URwEPJ2ZeDwdqTw8yuZtPIY+9TtB+Pc8Lt+4POXSPzwI1uo5
         TgyHuVHy3ruasLu7fSjLup0vgbwsxmC7FJRdu00OVbrLfHm7+Za6u6dIq7ukQyc9
         Ee7aO8tin7tDs4a8RiSNvOBbI7zSVAG918UjO7xVET1Vmgk9MTLPOrNSBjyYIhG7
         536JPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgMFFEPdQhEbyGOAK9df4MvMArILyiwBk8
         ogQ8PJrDGj2AEkU9/Eq6u/HzObwuA+27ZmOSO9pxqzou+gi86K9XO+7F+Lt8OC28
         F7Tnu1FnxzskUYM8LKfuuwaZyTxszoo8dbIfu7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         YaFcORS8GryxeHg64c/BO3OxJLzkswQ8TS0ZPYm6Lz2yFs86INUjPIxUqrs9L+E5
         Cbryu7STK7p604C8JVBmu7NgbLtKGiU8cf/uOxOdXTyu9wM8fBDnPFJ8yjxTKu87
         Ul0qPDcO0LsplhO7yRdvuzRsNzwBsJW8vyuxu6d6nbtPCig7jwJ7Oo06UjzCtGU7
         f5UFPXeaDz03aIw7igNmPFksrzmBnWg8FNfBum2Z6zwg1Lc8xdGvupyFJDzBXYc7
         UX6hOA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgJiF2PD8BCLwqY4a7uP6ZPN+t3jz6sge9
         8icIvF30GzxVX1I6s/2uOxF00zmrYLw7YtwaPG+nd7wmkz28MFbPPRXTSTw5UmC8
         K/BfvLOOl7zXP1K8b86BOk7OMrsqplM7Kv9FvCEPEz3b+r+7EqZuu/zqZbuVyQe7
         dfsJvIYYnjwQTMc8QP4wPCtGBTz3QM27z5obPBx9mTr0+cG7FGnUu0v53DpbjBI8
         3deWvFLvabyrNRG8NH4vvLNgbLtNr3U812NZPHstjruEHbq70LVIPM6t0juo6oq8
         rYOIvKLuDbzY69+7ofpKOygHIrxgyxq8zctCvKd6nbsY8Ja72CtcvPzXjLzIu/q7
         KV+3PCRlwTzj7Si8sBLNu4SpK7wJeuM7n5sQu4x97DotRR+8OqSBvPHxyryQPSy8
         pSjcvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgimsPO7w2RLxXbzE8df4MvMArILyiwBk8
         5YI4vM+HJDyFAO67dnWDO/N9sLunVLM8CJTtOj0DNTy8EZO8jiBVvCPnaLynIoO8
         dFVUvDuBXbxvMzI9m6rnuh9X7DvILAk8yENMOrS1Cbzb+r+7EqZuu/zqZbuVyQe7
         ykf/uhS8Grww8rw8MysLPB7ahDyPgSW7jqYKPCgSGbwh6oI9hgURPbvBxzwA0so8
         4SzJvP5VUTxKrBa8Ji/Fu7NgbLvfSqU8abOZPIkwBz0hTDI8aaAgO1OGLTu3ADU9
         mQP0PPe+tTxf/9s8mrb5vEcwvzu86JO8kRtpOad6nbv3lAo9HZu7PJFM/DynVCq8
         aww6O2uk7jpP9hA982nWPKInMDrSePE7l6/POwMUBzwaZJu7iY+nPVvsHj3FGnG7
         tUCyPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgOWMAu0ImHLzOUEE8u1crPOXMIT3xAAm9
         BujqOt3ViTvfnhC85W53u29rPLwJHxe8iiTzO4jadLwK2428XhMlvFLgwj2Cvhm8
         8gE3vIBbjrxmglK86q0EO+7aJrzEySu8o4dfPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu/D3Oj03eM88u0BAPGKDtjw7Af87vUSoOwMWwruoY9o7W9EJPKUUnTyU1cY8
         D6OHvAWpU7zzEsY7EkkUu7NgbLtyuKI8VK0OPKo4IDyngNM7NivMuQZM+zpdMww9
         gG7gPPW6Fz1NKt48P5DGvOrxTrxxjxs73cglPFN5kTor0bQ88Vg+PFzB0zw6sG88
         INUpO6zSPTvfBzg9v4crPWnNqDweyY881k4RujX9njtAICi86wZ1vPbgv7yQPSy8
         RfuDvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgO0EMO+qtKLww5BQ8u1crPOo3rDwrpwe9
         HuorPUxSAzyS9cC7+jg9PWd7vjzbolc8VnPfPIaafrz0yAk+H7YsvGOXbLwMUIW8
         3qNrvFAvnLwsq1a8LAxfO07OMrtbsw+8W5PTu8Mgojzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu6iyzDwUnM08BADdPP8BhLyUoPw8HL1EPEcfpbm9aeE8ShwvPI7fBjt2PP07
         FDK1vC0SYLzrsYS8q3oGvLNgbLtdUoc8R/tCPCQICDzzG748CoouOSwTYDxzaqo7
         RPIQO9b00rv/opG7DkUpOCjU6btUDwa8aIuEu6d6nbvpUoq6COw3vILVn7oBaCk9
         FOrkOybpkrsnA4a7aSM3vCeFFbzURqu8xhoLOgKyBDwIBsw7IeS9PMyDVjyTc0a7
         qnjxOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgyfGCPMhuKTwPdcq8u1crPGgvFT0/JQW9
         O+ouvMC5dLsVJw88ILNTPITNeT1/Ec88H55DPEJX67uFoZK8ARNuvGFPbrwrwIC8
         urEhvE/oUbuzj2k9CnjBuyGbRzwGmcY6JlIDPCUacTvb+r+7EqZuu/zqZbuVyQe7
         dfsJvIHdLD0Cvb885G5SPI8NAbug6Ay8DCygvPr7jjwl27Q60xOpOx6JTrtOels7
         4PHMu0za57o4NGi8XxsROrNgbLvdu4I8oQ2KO1dEAzyigSC8lxcFvQ5g0TwkJ0O7
         5mKAO0m/KrxqqRC8dKgMPJGadrumGiq8nrw7u6d6nbsnUJi7GB02vPQ2AzwRpe67
         umXIvDbGsDwBtLM6gBUfPFksrzkAlhY8Quf9uw+687wlmI88AJYwOwSlzTuOhdi7
         2FFEuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgkaw8PVQYDbwtcvm8df4MvMArILyiwBk8
         4lkDu8g8yjx8TuI8Ouzlu6xYPby6CgG8GU0iu3/1UzhUQbk8RQKlOk3yirt5foG7
         wTXDur3IO7ttf6u7b1A/PPAegrvEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzTAyy8fzImOozOBzuLCXq7knDfPLc27TyouCi8JXGmu/zaP7wxJ2C8
         7mVqPF36bbvt5CC8NH4vvLNgbLtlimy8ZZ4zvKvc07obkAe8cVzWPNHztDytCTm8
         nwd+u8maJ7yayC+8J7ERPNHbl7tI4Ca87kUUvKd6nbvEQy68R4r9u75qcbjZ3GW7
         hwL4PKXZAT0tqd+7mjMJO1BCsbu66IS8kT4KvNiDmzxCy0Y8ThjKu+GpL7uQPSy8
         Ma5EPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgMnwZO6b3G7yFjgQ8GoStPOXMIT1on726
         A5i5OqeayDsLsJ27HtjkPD2GoLsfoO46Fq+3POotnzy7DKS8VVtbvNIcXjxUOx+8
         MwRYvKnASrwcsiE8GzWTvB9X7Dtvhnk8c2IXPbS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu6p30zwRaHw7PyC2PGKDtjw3IK87AGx2OigShTtHrBg9smLPPEaQuzzNLyU9
         oiyCvJAj3TpeXLQ8626XO7NgbLuGSxw918geO0sy3DyaOUY8OASWuzCr3DvTaGo9
         vtT2PJOW4jwLLBU9SxvOvAIx/TpQ2KY8T5YQPKd6nbtg1Qg9k+gFPIsP9jzePpU8
         /6i6OWk6YjylGKA9mtglPYDIzDxAVyg7tP1nOrGX2Tsy+dC7aSe1PJa8ljzzgvi7
         aavROw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqtBwuzTRGLyg71U8NlIRPeVyxTxQbEa8
         4aQGPS4ByTqim2e8IZLDPGyK1DvckWo92cYQPSMrS7z0wwG8CWCluUsqDD1FBRg8
         r5uIOmymbbwbPMW75ICevFjjHjxL0lC5Ny9FPGdDYTxiBe89d8LGPFULkDyVyQe7
         /zs0PIg34zuia4Y7weTgPCtGBTwYbQE9RZ9IOxecp7yBUas8d8LGPJWnJD2Z7qo8
         z8BGOtqGPryyvq06g+JLPNkSCz0bo9w5wQJgvLsJljxulP08oogLu9DrsrxKb+48
         y1ShPJzI/Tw7SoU86wzgObgpJ7xs6i+705DUO1G5Mzwv41E4RXxnvJhrcTzcTfs8
         zopiO+6XHb12IIO8YpaOvFWXILzBL6u8Ysj/PPcIrLq1UiU6m4aMPQjsSD1E4gQ9
         LjQtvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg5W3xukTWarxKl4k8Ht0+PNro9zzrSOe8
         Qv9fOhbPcjyG6Im8R6cRPezxUj0Ig8c8SSeiPERnj7vPwZe8k8Y5vLgJwLt70Iw9
         EzJAvFiZqby3qUO89AtMvIGO07uYzfq6ga0aPeltj7vZO008EqZuu/zqZbuVyQe7
         dfsJvLbfBT3YOqg8ayazPDZ9Rzz8kxo8/yNVPId4Sryj8wE9/3HhPGTPXT2BITU9
         vQuMvGdlszwMciE9CuZ0PHkG+T23ypc8IjnJuxO2wDxfE1Y895o2PFFTMbzxkPw8
         OkgJPQM7iz2cMFQ9mQSbvBqevjwwkEI9HM7FPDJjBD4Fsc88m1FauyZJ8jyJifM7
         f483PB+Ny7uqgfA8RrzpPGnNqDwOJwi8r9ETPAsUUjzkp1S84V2OPBDZ1Tx1d6Q8
         m4pKvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgOOyOu+WsQzsm/Rc6Tt2RPdro9zw6kIi7
         SnpAPDIAxbzYBU88PzXfPKGSnj3kAYc9Ww4pPSELQbsN34i8XjDaOmgFlDxJmAg8
         aIkFOftxPbyS8KK61s1WvQaZyTzfHO08nEMhPWfNbT05Xsk92KxVPa9v5jyVyQe7
         fCEXPdgvozqe+D28mxn5PDZ9Rzx2F6Q85uSTvE+MLjy3D2s9Yd1CPQ8aiz2Ho/48
         0hXzu+KE9roR9Qy8pmvePLNgbLvCJIE7p5DGu7qpJz2cLPQ8x+U1vHLpR7scoHo9
         Z90kPaN6RT26xQY9thosvLp/A7xeV5w79rCXPOdSijzew2Y8D3ANuvF7Ej1W0s88
         rE00O12SlLx9Icw8UAfhPFubBDvBhjS84oniPDOoerxcaAk8DX2bPT60Mz1yyNk8
         Sik5PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgbjZZPKPMCTybeKa88KmFPeo3rDx/V4k7
         8LJgPOC22rwH8SU9wNMqPCRQlblPdxE8eMvdPKC75rklgxI8ND8mPDNNUbtgXZq7
         hrcaO0vA6LsJhLy6nhlivcF+/DzbhIg9TvnLPBPmlz05Xsk97CMLPlULkDyVyQe7
         fZdXPCtxErrzPoO8UlLAPLeYaDxtxfM7H3HEvE5eBD1kar081YENPQ64gj1ARQ09
         sz9TvNi/JbwVJHa7+MztPLNgbLvH4xo8KiKkuuhd+Tx6A4k8+GQZvCNVCzwx2y49
         qaAkPaSdgz3Fix89kCgxvEWoi7ztKDo8qnu/PCUIVDzET1c82504u8XMET0x9H88
         kAHwuxGHXjzw1ks9QqFNPRFvJz0Cxla8cOu+Ow53j7tNu8A7h+QMPWUeHD19xvE8
         OJkDvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgSeMfO/hTEbwOx+87rh9CPeo3rDxXHey6
         XtoNPa9SGDu6Coe6M39lPd/x0TzULrg8pZU6PTEEiTwfIIm8a7iDPIoiI7uAUnK7
         Q5gsOgvnX7xiBrS7TY4Kvavyfrlvhnk8GM2+PF8FvT0r0bw9EqZuu/zqZbuVyQe7
         YaFcOSs9FTvRxYe82SomPd9nlTzXhn88QpqPu24t7zvK9YQ9XN07PTbnUz12Qw89
         1UiWvP7xvTu0gik8sCOCPBuVrzwbJaw8QF45vHa8Jj0Hd7U8niMhvFqFAjyrKCg9
         qX0DPWBIFT3NI848yn2XvGL5+TpQkuY8BIqEPCAO1zzyC2A85CGhPJm18TzvSYA8
         vU0ivD+xdju5Kjg9REoHPfSRqzyYcQc8gYsVPH97XLyn+oI8x8bMPCO4sDwiZ9C4
         E3qAPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgTIdhPDC11LkFyDq8klHePNro9zwlzt68
         efZ5u38rJbuhBEo805FwPDCZYz1JOMo7RcmoPKDyGrxtqpC8TkhCvLCzW7z8Fmu8
         8bXCuksjkD36sho8U+mHvCGbRzy9LNo7AAM4PDGf9DzaX405EqZuu/zqZbuVyQe7
         fZdXPFBlbDyrsYw8V6acPDZ9RzyT9wS7nhSoO5MwZTwXJNc7i7qQPKNgzzwm2cI8
         LzlsvBwLpDtR6DO8fQZ6PLNgbLtLclQ8jY4Ju/CSiDxnF+Y7bsh4u64mRzzHFYA8
         XI20PCdwtzy5cZ08aytWvI+HNbpPH5q6oJWGPKP6Ybrt4Go8jngSPOXVsjwDHHM8
         NEJzPKMsq7uFU508tvyDPHjKBDzWYhY8GFNBu1WTwTszL0A89dwiPK0znzxB/Rg8
         AhIluw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgS4+xu4347bvblko8fQnBPN+t3jwAsSq8
         nGVJPEnwY7spSxe8rytIPcAP3Dw6qxo9rVAEPfwMfDxohqa8ZR5rvG39ibvpB+O7
         ymOxO9T0ezx6zye51lOhvIpfZDsqplM7t9knPdKLujvb+r+7EqZuu/zqZbuVyQe7
         YaFcOb5sdjwLeFM7C0f9PN9nlTyei4g6td3bupqaebunFgA9jvcCPQnZMD1nTAU9
         JbNsvJwL3Dq7+/87K6VqPLNgbLur4VE84ayCu8Sf5zwWbZm7motKvGzlMTynAow8
         cLuxPJlOVzxROFI8hovIu7BE/rsB+pA8Ef90PKd6nbtv8kk8c9kgPP4IojyxAFy8
         zrCZu+y/njtmRws75H6ZPKfcDzzhhKK8CGi/O779i7z4E5I8OxGmOw5cFjxlSuK6
         /j6rPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgX1E0vDFyUrz2Kr08BjyQPN+t3jzoVAi9
         fpLaO9qrZTx7MLe8GnM9Pes7RTwhmIQ98o3TPFvEfLyBnZu8lGzBPRO99Dyh3IW8
         xrZtvHYIqLyAgFm89PL5u1afwzu9LNo7UU4RvGfNbT3b+r+7EqZuu/zqZbuVyQe7
         7T/Nu3bMqDwZQs48DwjfPMCPlLwJzv87It1ZPOZp6bzjrkA8Lqf5O9qSPzcOWd07
         yWG2vPkIgLwbFZ28q3oGvLNgbLvna5484eBdPBZBADwWCQM8afmVPMlACb1cPPG7
         yqNevMYBGrzxO/u7kmhmO38pN7x/xHO8N+05vKd6nbvagh+7+ViRvFBqnbwb77w8
         yoEPPCyQVb00ADm8mqGGvFWXILyJO7y8Gng4vOQcnzzCNT066TkovLFXJLzzgvi7
         j+kdvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgStivuiqYwbtCQfM7u1crPO/8kjyKRQa9
         WiEMu/OAxbqCj1G7HTgkOrn8v7uQR5C7RkuCOx12sbv4E1k907nSPKg2FrzxyHm8
         2mHguxtxb7zdMwa8kf2uOvjvEjsODa+7fyNRO1XeGrvb+r+7EqZuu/zqZbuVyQe7
         dfsJvMl9sDzfshk8Fh7UO1NVyDueHTy7mcwmu5fO37kU/DS7ODbhun2YjDvJiBY8
         8q6GvMBkqDvbPma8OloBvLNgbLukEXY8kgYLu6PTS7qgx0y8eSu1usDXcDqe1zC8
         ResuvOrj1Lv/opG761mTuikrfrpj9Ao8C709vKd6nbu43U432UsXOu4JGbwRpe67
         z3FDuxU5WDt7ARc7nqiUO/hyCrzAyjI8QYMjvGGUfLs4ZrW55Jrou86TAjsriLi7
         KYcEPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgdK/3O3h9kDv1HTe8df4MvMArILyiwBk8
         Y48nvMA8a7uE8Mk7Y1WQu0YoIj0+XP26bVk0O9bQFbwOcIi8qxIBvO016jwRAYY8
         Jgvpuw1Ii7z9ZXU7/5s3u1afwzsqplM7LeqCO+ltj7vb+r+7EqZuu/zqZbuVyQe7
         YaFcORS8GryA0qm8O1hfO7eYaDwSz1K8TT9/u7/XrzvX8+27V6ppu/zaP7wxJ2C8
         7mVqPH0bFbz742I76rDZu7NgbLtlimy8DluoO+2S27qoS1u8l7w+vE+FODzImF67
         Et/nOQrombsEif+6nEY6Ox68Sbwdy5k8aT4fvKd6nbtR0Ky6e2QaPJ7qSDsT0FS8
         PI3QvNNOPzw5vwG8YbzqugiL3btDVeq59ldHvHGcijxNjBW6Sea1O25bTTqq6Ca8
         DSJQPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgjA3ROWEj87ss0/Y7u1crPOVyxTw0lQa9
         ikUYu65YBTu6rm27ykmfOWKW0rtawNm7AIILOyc3Mz1KhUe8K482vJNaSbz5bWO8
         t1gQvJBQdbzuaeS6bjpAuvAegrtL0lC5ytYqPKhs0bvb+r+7EqZuu/zqZbuVyQe7
         7T/Nu4fn6Dx6Yrs8qnTkOx7ahDyk7AC8RZ9IO4j+Xbs7CB282+QHvK0avbn3g607
         Z6hhvEm9AD1mqI+8q3oGvLNgbLv1LTU8GkaWPOAltLuoJhq8UHGWutyiQTslY/q7
         wesHvKrcd7s/J1E7HSvlu1CbdTzsER67qTElvKd6nbuVrQ889vkJPOF0C7yNDzm8
         6OgtuvAOkjsX7Pe7pbnxusQLkLuYuqk8ct+yuxG3nTtgocy7ek+Juzf6dzv46Ra8
         ouHGPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgoSliPEBNH7x+c8q6df4MvMArILyiwBk8
         MMpyvMhXCTxyIVC7tI/Guz1DG7xFXBO8EQv1ukjYKz2Kr7S7VNNovMg8b7yfAYK8
         WLxhvObhhrxz+J87px2GO/AegrtL0lC52PPPt7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GrydILU8ZvEwO6H1pTwajja8jDjeOxzbibv6Vwy8jhrSu1+lNzsvbDY8
         BhsCvOcC3jxCT+K74RwgvLNgbLudfzs8uEB8PG6vmrsrm/q7m1R0um7YcDuC5FO6
         GIxyuzwU6TpC3kc8hr6NvBZ3rDy085m6gXYrvKd6nbtYZpY8O+2TPDN5NbvkzF+8
         Rj6uO9htgziKeSC8ZqQqvJTB/rvRtYs8UhoevJjvFzqwVxA7uT/Fu9ASv7ssQAy8
         K9BSPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQPEyvFnjIbzozqI8jzMWPeqRCD1wPcK8
         pIaUOyFxgTt79Ii8GvtjPQkadjyboi89Do8BPX/4frw6FKe8dpRjvFxAfbzupoe8
         avK9PeZG4TpcDzc8LMBAvPjvEjuYzfq6I4aDPEnPCj3aX405EqZuu/zqZbuVyQe7
         7T/Nuy3OMTw813g81ggEPdn0xLtxJK87cnBWOw3/lrz8isE8d4p1PFKBEjxwSF48
         mkuovP28mbyCFYi8q3oGvLNgbLs3eas8JpQFPTd3mDwO9Oc7aAoBOz+ugbx9o/Q6
         lLLZuohc5LtwXa+7fbSoOmrpkbwV0847ZrkDvKd6nbv9DNi6bap1PL4sxDp/04W8
         UGVMO7om7LpM1hE6ivaIumwgJrwUGJY8fjHGPIvYRTvl6YK8f/uIPKNuATyTNKO7
         AjtuPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgP5tOvDIWR7zUb8I8jzMWPeo3rDz+STS8
         J1+KPP1/NTwmrwe9e7FAPYUjTDxXLCU9HowBPR/p4zztEpq8btFpvGBFZLzbZV+8
         lPtYPRObjrx8JRS88q2bvHSHCjyYzfq6GM2+PNGOIz0j0pg8d8LGPPzqZbuVyQe7
         7T/Nu3+WpTvSVSM75THzPNK9grsEz9k8gQcAPL7/A701VS49smuzPKTYrTzm/Jo8
         RkOCvDJb4Dxicoa8kHP4u7NgbLtqOQ88R7I6PDA1qjzw3sE8zJx/O/EBwLyj6ow8
         iKXVOzSrpTp6Qos7nb0RvI3meTwPTpa8DWsKvKd6nbtfieo7H0yDurtzmztJ99M8
         RzTQOxY3Pr2VaSG87C9uvGwgJryFUZ28K5UFPfLPiDvBn6u6BchCPe9o4zwsx1u7
         gkBDPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7AmaO51gArwFXJA7u1crPOVyxTxJUwW9
         UEjXPDx6gToQOJE74qJuPZ8u7TpRLDM8kIv8PEJ5YLwQJpu8aptovPu0eLxc9YS8
         i/hMvBklLTtXUII92LFRvCGbRzyYzfq62PPPt4AOND3b+r+7EqZuu/zqZbuVyQe7
         PSePPIfn6DwnyMY8ydH0PEkehjv2yXE8BwMSO33iILqQrhE9FTKvPMKPyTu/9aI8
         2Z7JvIjymjwJCnG8dCJjOrNgbLt/vdI8HeylPIBxtTxszJQ8Iq0qOtFgEDujhK08
         XWaDPDTvRDuTMck76hQpvLRbjzzTwTq863vHu6d6nbtvCiM8RcYIPJ15iDxKfT88
         3QeKuYmLmzsimh494Me7PBWGR7suEIo8LKTPPIjxoztAvbO7UdH3PCOA2TyQtt65
         CJGFPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgaSn9OgRJurs/UY87BjyQPOo3rDxtW6y8
         04CaO/Z3LLvBBkU6tbqDPTLBHjyiv1g8yKUIPcovgLzwt6q82VVIvIoVrbttlCg9
         I93mPPbgn7tmpby7DQiWvFjjHjwGmcY6Ny9FPAjOTD1+0TA9EqZuu/zqZbuVyQe7
         8IiGu8OKfzxxhDE8C64IPbBhJjxLyUc8KUSdujv4kDucgAk9qr6dPF+lNzvvjw48
         0RqbvAfENrw3bIU7myucu7NgbLvHRGU8ww+VPJiZoDw+2Q48Q/ibOcXKqzuZkco8
         G1KqPBQrKDz7E1Q8rXBhvNOSZjzs5yK80lqMOad6nbscsHU8SAQkPPHfsTzwZnG8
         fXSgu0L/uDvKOou7TOUFuvhyCrzYc+W7dW8WPTF1lTuUKO+6TNWsPLhojzxe3q27
         mQwyPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgJq4Eu4MUDbx8PjI89UwEPO/8kjynJQe9
         MvewurJGPjuNt+67uEYru0E/obu2rVa7nLj6ukuER7wqEpK7Px/FPUiTA7yb6Se8
         4acGvBkycbxDbC68aXsMPAl/ErwODa+7vqYrvJGK/Dvb+r+7EqZuu/zqZbuVyQe7
         dfsJvMPB1Dwtn7k8sM1ZOzZ9RzyjWo+7hK/iO3vq/LpfmQG8+KoHvFLbdjovbDY8
         udduvJNaR7zvlgC8/tsVvLNgbLtLz1Q8f5InO0BLArylBTe6J5k3PGEiojtQYgO6
         VEYuu3puD7sADHI6IGz5uyPWezwmlkq80fwfvKd6nbtXGbI7sTICu4pHNbp94uK7
         zKutPKt8rTziIdi7XSJRO2av87t6xkA3by4LuzQj/joA9x68SG2CvPmyx7yQPSy8
         UtzrvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgJgJvO9xhNrxKNw48BgFHPWgvFT2smge9
         8lgPvInyGTzs8bG7VGTfO9LfdruOMGs8ufenPBAyij2EHoO8yfJrvITMfbzNxo68
         5Wh1vPbLrrxNrkK84lEGvc9Q8jyqEd88nEMhPXKgsjzb+r+7EqZuu/zqZbuVyQe7
         7T/Nuz2p/jt6A8w8jIhzPB7ahDwcyFW8mTsPPCbWCbwSD2s74EktPNBu8jytqvY8
         btTYvIw0WD08p9+7Ya2wu7NgbLti0tY8QcC8O2flQTzvAyG8iyMIPAEY7ropqVe7
         iomtu56e4TpViww8t6livA2XWDyJEfo7kDszvKd6nbtR93U8dwNeO20CGrvi/H68
         KlwjPKYCejrNTem75pWHuiEwprusDzU7Bq0KvDEKyDvQ6e67fwJru9qPE7mOhdi7
         m+ClOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgFCpAPdudFLw/dPu8df4MvMArILyiwBk8
         lEDBOs3O6jxGCQY9Y8zju2l3NLz12Qy8l0J9uiTdIrzC26K7vbe1OxllWzxylzu7
         ah6CuSAEbTxUmpe76XvgO1afwztL0lC5Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grwfukm863MmO3OxJLys1om6D/cCPaVNCT2fRNq7SXZlO/zaP7wxJ2C8
         7mVqPI/zGLwu3iS7rjLuu7NgbLtlimy81WuYvDtxzTsPIyw7K53WPC9ZSTtQ8KW7
         o/2CunFUKLwc8gy8+w35O455L7wbpMG7spL4u6d6nbvWRgy80rKMvKhUOjl70PY7
         Hjm1PI5CQjoj04A7r/rQO4xJe7ZmUz27tROvuhx6+zwM8fI8q/3+u645o7oSlRG8
         MWZtvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgozzTO+ZP0jpKW+27u1crPOXMIT1rBQm9
         WDOLPFyHprxyy9U87uHzPPtOzTylwDw9xdynPAmuerzcvKO82Z9RvBY7Xz0n5g09
         /gVcvG6Rqbzu41O8euCqu/AegrvEySu8TvnLPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         ykf/uvD3Oj0MBdA8AMe1PKH1pTzvHZg8mnQtvBlmdzzxBxA9TAbQPJV4TzxFx9Y8
         vBuSvIvv2zqY7wE9qvPJubNgbLuGQcw8Rh+tPGVlzjy6mLM88sF1vLvchzwrLFA9
         dIYIPWhjxDyAC8085I6ZvJnYYjvr+AM9N7fTO5rNFLs74ss88rKRPHE0Bj1sab48
         eW+3uyA1yzuZOmo9hNglPX4DsTt+UEK6CHerO+OOyrxpEuY8yuVruxzigTvGipi7
         NlYBPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXZLNOg5J57u8Tck7zEa3PNro9zx7faW8
         7vxFPBRbgrrfT0u52ntJPHThDzwMXc88TxPAPLl9Wbw1Fpu8uyMMvAf8Uz3LAjU8
         jfeTu//oQby0Vtu7/9qYvIpfZDvhOee7t9knPU452jp+0TA9EqZuu+ub5juVyQe7
         dfsJvOtIlDx8khU8T+WvPKH1pTyKzR08t7hCvMEVajwGBlU83neTPHXazTyfB488
         2B0KvG2OXrxxNjM8rc8KO7NgbLt9+6c7k8pCPNyacDxfUUo8Y+2VvB2Auzwwt+A8
         mXzfPOGHIj19i+I8UCSEvIsVkLyX1NE8t29gPDl+KjxN8188n9qJPHAN0zzLqKo7
         JSkpvMH1aTwh4t48QC8TPQv/7TwGM+U7abcEPP7hHr1W/DI9Ml5rvK70TrzePhy8
         d4GFPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAglV1SO8rv47oRYG+6X+fLu1j/bLvz7Qi9
         muZlOy7U47vGA+c760OCOXeL1Dzcyjs9sjTIO+N7crxQLZm8apIcvM8Qjz3qgoI8
         wNBTvLppmbxwqVi8QkUIvLjWqrsqplM7TvnLPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         ETgbO/D3Oj1KNc08psFOPCURxzygKC4830CMulLuEDvLSTI7Y0uHPKymFD1Rpfw8
         fyDVvACeN7xtWKQ8yX2aPNkSCz3cI9E8LorSPKIThjwg2Qk82fQYPGQUu7v0Gu08
         KKDyPCF8VD36pEQ9z4ravEPqmjwzz9I8I119PKJtuj2tIPE8pbmKPGyV7DxscAk8
         SPorPLqiyrtbetU8xk8APfSRqzxWchM8LKcgOzGpALyu/787tQ4FOjhu4Dv9BW05
         clIRPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgjx75ONfwybv5+9I7u1crPOo3rDxwygi9
         e8e8O8y7ELudxcm6y0kMPZX8Jjz/xTw7YUGYPHOwAbx4SYS85z1OvGWtVLzgeXe8
         ObpNvJYLlbz0RoM9QkUIvFjjHjwGmcY6k6odPGMhgTzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu6iyzDyQZcw8NReuPDZ9RzwIxBo73vWCu+7kabpJiCQ85IL0O8KPyTt2PP07
         9aUHvPXuz7srAhO8XxsROrNgbLtBpG87bBRhPOba2DsY+He7Qfu1uxMPHDsmrWk8
         +fGXPOTzzDxmsKs84T2cvDdwKLxiSSG8iq0UPKaZpTu9qHQ8+ODAO03djzycb6k6
         MDapu6egJjswQs07ONwyPLhhMbuGyNE88qcnO3y0K7tMIsq6Oj5HPOEwWjz2zok8
         Ux/kOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgym2YO367Lzq1Upq7R215PN+t3jxXEJu8
         m7fvu08xl7vGx7g73LyPOxjicTzYOoc7i1ehPMenbTwCrQ28u3B2PNeb8Dh74g68
         njCmOjcVj7zr+kq7aUlovI7nmjucWUE8Ny9FPMMgojzZO008EqZuu+ub5jt212g9
         BlOUO1BqwTy+eCe8qxOHPB7ahDzp6+26h9Q9PMKu+zt26Ls82vnbPEaQuzxYEoM8
         2ByIvNnPWjx7wUC82x8tPAQJEjw3z6s8zWInu5b+wTwTXYG7XYnzuoVSsTzNxy88
         mId+PKMhVTzeJBY8TAksvNlhdjtG8J07bYCgO6P6YboNZjw8T2MkPHG2dDwVslu8
         ktJfPC5s0zuRShs4NKcOPM9Xhbr9bCa8CNgDPLRSkbxNneI8YZFZPH7DgTyLTz48
         lFo2PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg69B2PH90ars27BW8zEa3PFfgYD29R628
         /0jJu05hKDu2kgY8fmwYPOUn8zzhX6o7MtyQPLsmK7zOqkY9zM3EPD76Hbx1fgq8
         uH/tu6fc7LvxRge894LOvNwi6DwUKPs8c/PRO3Kgsjwj0pg8d8LGPOub5juVyQe7
         /dSgPOiSDz02GEU8Ogp8PB7ahDx2MrC6xdlqu3PRkjwyBSQ8vw/CPCEUED1BrvI8
         tBuPvHmyCjyRc4a8wyrUPAQJEjwx2W08n/d/O3mxrjwiI966zro/u8gBrjyDfSQ8
         FL+HPCMohTzv/3c8hpuCvJdtazo0ICI6/9scPKP6Ybq3XYw84CxcPIV7hDwWY1g5
         wIQSu+fysjyKk7Y7p3u1PK7a1zzFDBG7F+myO517BLw13uE8BrgaO0FyJTxbqBM8
         z0ZKPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6TrjPF7UR7wqgjK84I7UPOo3rDxfsBm8
         F68Wu8CPpTzDcCo8ppmHPJYwlzy6gF88sad7PFiAkbqH16C8u5dqvG2SdbzW+I88
         Yd6Eu/C8f7zdPec8dBi1vIGO07vp/6E7yLZpPU452jrb+r+7EqZuu/zqZbuVyQe7
         dfsJvH2CHDxQ9h28itOVPN9nlTxDNJy7djuOO9nnIzzEZBk8zXyXPLz9tjx5AJc8
         2DPDvCWg1Luq7Jo8WdSJPLNgbLsf/Mk8hHwyPMCEijzmbvy7aIGqOgaU/zs7sXI7
         WNBGPHMCYDyRxjA8Ll44vBxP/7tYUjQ8OYqFO6d6nbuEOS48on96O7VPUzyg4YW8
         Z73muyw/gTtVm/S7WgG+O4qgsbpQPJO7X0iYOmoTUTsAasy63qINPMu+HDyBPcg6
         vaMXPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgEgqFO1tvPbx84g885OdlPOVyxTzH99O7
         Cr+2uyLLITxIZ9G7qcwRPSke+DwqFG88ZRTOPDOyMLylS4S8G0sfvBjxG7p4+Ai8
         psJsvNNfiLxcS1I98q2bvGdXgjxA+8I8q3SkPAdEQDzb+r+7EqZuu/zqZbuVyQe7
         ykf/ugTqtzzJWOI7auTVPKH1pTwe/MU69NUePDBGprtjA9s8pryUPGqmGzzm/Jo8
         9ZtcvGMqZ7x16xC8myucu7NgbLuBAZ48GvqRPPfGvTzhKQQ8Vi8zPMzSybtqZg09
         zRPvPCpBLD3oE0Y9Ex0Nvd+ku7xV1ok8LIYsPEjjGT0POBs9y72iPGD86jzRcAW7
         8BkkPOQ+T7svtc48zUi2PIxJe7Zbtq08k6SuO24/2Dv/B5C7xsjDPJgCsDyIWMc7
         apBiuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgLK7tO9LIE7zJ11o7u1crPO/8kjxAmwe9
         IQ0LvG9l9DvHhSm7QlLKPF2WlTpklJM7jfPFPPFUa7wPzKi8/rZuvBrdgLwBt468
         izFxvHiqmLwvYKQ9/9qYvM9Q8jwGcF08Ny9FPMMgojzb+r+7EqZuu/zqZbuVyQe7
         ykf/usl9sDwW6808QKDOPGKDtjwJna07H/wGPJw5bruvaPM8yNy6PHXazTxBrvI8
         X3mivOOdcbxpQE08rc8KO7NgbLsKB8E8DYChOaxa1zz5ueQ7MARGPEE05rsHHxs9
         yQr3PE0eLz2U3kc9a7gMvfPnvLwQw688ZYocPFU9Jz0fWRw9cJmrPCGu9jx3X1K7
         xHNHPIzwhbuo+Aw9ezTIPEXp3bprjI082h1AO4w7AzxV/dq7coHJPGua3jydz4E8
         3GptvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgNkzOPOE4WLzFQfq7df4MvMArILyiwBk8
         YezuuyjYjjzweaU7gEOKu88HADs45Rq8SqKXu2IhKjycHyu88SYsvLV/cryTKz68
         mIp+OxEL7TxJoQQ7m3RIO47nmjt0wG27BkNZurS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryDOUo80J/kurIdWDhehgi8A0yZPAYaWToR2Vy7FE9uu6CcdDuDsxs7
         pp2et4O8/zwLN4m8HJsLvLNgbLvfXSy7/+ebO7ZtG7ts5xS8jglVPBAEabt3/Bu6
         m6VZOrNFsTp6Qos75KBhu0CTXTygxi88mYlTu6d6nbuHwKg73hPJuj/eGTpN6i68
         e8ucPCeZoTvHMMS7N+86u6xmx7uH6CU8hVcGvOHmWjwoXEi724UeOa6/1TtlSuK6
         27cEOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgcYxXPHPjU7z2gx47df4MvMArILyiwBk8
         PDA5vFK9RTxDmx27vAdHu0ErtjsC4js7iM23O5ggcT1NhDy8qrtkvGsddbzXA4a8
         D6NjvMsgmbyQAwy8aUlovI7nmjsyQyU8u1HmPKhs0bvb+r+7EqZuu/zqZbuVyQe7
         ETgbOxS8GrwfjsY8UF3aO99nlTwAgUS87ByNPBwOsTpOHEa7I4gkO7jjArwqM8G7
         YxPcuG/gLj0xyWW8Ya2wu7NgbLvZxfk63bu7PKNIwTt5igm8XdwdO3ycIzxiG1W6
         fkKxOzznLzvAQ8g7RlwGvHaGRzy9++A7+M4qOKd6nbssQPw7gXqDPIiotTthdVa8
         /QRdPMuOpjvG8eO7S23duYqgsbq/3Ks7w0nGOU/MELxvd4k80VWQO0hwHDyTNKO7
         LSjkPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgcs0mvON667u7KYY8Ht0+POo3rDwlGwe9
         63JWPHOsf7uKyUK8WroxPXdopTytyqA9G0zkPC/ufbwbtqm8EcNVvPFaZ7y+d6E9
         WchEPDdEnrwTz1a8Xp8CvKvyfrnhOee7geKeu6jOKz3b+r+7EqZuu+ub5juVyQe7
         +ovnPBcbvDxAXcs8VFPVPIIdpbz2xWg8c24Fu6b1u7ys9Xo8WkUmPNyREbv3g607
         XSOYvMMQmbwvN0A9VrPKO7NgbLvHF6s8nqCbPBpvKTyFX1Y8EhRuuvUHBr1FzdK7
         qKrvu1RWH7x2ohO8Tr2kO/aMV7yHQtI7lLb/u6d6nbuT5927GSZgvGRcNbxlq788
         pDgRPHprV72WGYa8I16jvISpK7wkmrC85vY/vKftGbwZjgc8lhIPu0GmlTv6HzG7
         xAWjOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgJXoovKfsVry6dLo8BjyQPOqRCD3EQAi9
         L+4CPDaGgTwXsbm8HXE2PZxZUjx9GYw9DNLHPLyyd7ysUZC8wZX0PU76DzwMSYi8
         pDlovIl6pbzjKlm8WEyNuni9wroGmcY69NI4vIAOND3b+r+7EqZuu/zqZbuVyQe7
         7T/Nu4rT0TxgY848BNXYPIIdpby00xM8KXWKPCeY37yXLRQ8tp8eOr5PFToVlwY8
         XfKovFrVY7y6yzy84RwgvLNgbLtmt5E81jkEPMra0brb6yA8dKSZPLPVFb0zQvi7
         npJqvBYzFrwHFvC7g3RCO7vkMrxS71q8G6RFvKd6nbuZEaG7MrajvCfhq7ye2bk8
         meUWPDM8Wb076EG806OFvISpK7xL1cO8ZoMovHAAvDyz8is7qDlFvLGYkbwSlRG8
         GMqwvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgh67NO/8qNDwgzou8df4MvMArILyiwBk8
         guvzu2kaWrwCZV48kZTfu1bhHrxwcPO7bhG3u2dSajnhZyk9HircO+QkeruA2xm8
         wbEEvL9CG7wTjgK8b1A/PAl/ErzhOee7Kv9FvKhs0bvaX405EqZuu/zqZbuVyQe7
         dfsJvBS8GrwasBI7lgZ0unOxJLwGsZa7r/ENvIrk0TvI6o48lzc8PNyREbvmljs7
         8Nj3u4ZjFbxbN3e86rDZu7NgbLv5Q5k7JZZvPG/lhTz0Qo07ETyVOhxBubx1IJM7
         qlaGOUYJBbxBRrm76/eGOs46B7xoRzq8ZrkDvPu5ObuTNFW7jeaNunhEIDt1Cpw8
         xrSVOgNnu7zxMbs8Vo1BPJTB/rtFH8o8jKqFvHk6HLtREIQ6EFOyuw0wJTsn2e27
         V7RTvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg3ZU7PcqlHLw5Uu+8df4MvMArILyiwBk8
         rh3lOvJ17zz31QE9Ib+2u/xsWLs0bbY7F4gxPJH1Xbxa/Hi8FXAEvEamz7vMk0K7
         xOyqPBdPZj0qWwC8v87ZvPKuTz14xjw9c/PRO6hs0bvb+r+7EqZuu/zqZbuVyQe7
         fZdXPBS8GrwdxAc8bvD1O48NAbtoaeo7G6PGPAuyUTweSgE853eNPEbSkLo2oPc6
         oBDRu93nbrzT48w68gJRPLNgbLsXxbc644otPL1aiTzzOoo8t7+cPNnPG7x7gNo7
         BmG3Ox/Xm7sZ0We7nQPkOt/1MTsmKca7JwkYu6d6nbtVvIS7YM4yvH73QztWVLk8
         juoRPKJTEL1xs5E7WDKMOn8Zs7lb4L25wu3AOnFwDT2V7QM9Cl6augpQhDz0+yg8
         aZ2Puw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgY+qkOy8nwruOpQA7u1crPN+t3jxoNgS9
         DhtZO50f3DnlfRI7W26DPRAGvDvb8iE8GYvrPOTLS7r9+Ze8GVtTvA+Kdbz6X4m8
         j5BZvPNma7xUsXA9C5ETvM4Agzp0wG272bNsPHKgsjzb+r+7EqZuu/zqZbuVyQe7
         YaFcOTOOAj3F/8Q8HuLwPFNVyDuixwo8/7qCOsOteTpkJx49YyGcPH2YjDsvbDY8
         flWHvNHgrTylrkq8qvPJubNgbLsLmmI8QL5KPKfznzxMu4Y8KAiEOXkAd7kiEgw9
         tvaoPBPiITz+dmA8/LVwvDFDnjyExMS7WpZNu6d6nbt6Ync8is4oPKb3szy9vxY8
         TWNauiWETbuNl0E9tGzLPFBCsbvZ4j08RzO1PLELaTtcd1S78FwVPbk9ujwB/Iy6
         cIM2PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg9nW5OiRvHryoOhQ8u1crPOo3rDxqDgm9
         NLPiPIpE0DsjL+W7rI83PdWQczt6wgs9Au7BPMeMdT1aPqe8W9RLvPySY7wpyG28
         FZhDvKG0krzoNRa8CnjBu3i9wrpbsw+8GM2+PFXeGrvb+r+7EqZuu/zqZbuVyQe7
         7T/Nu6iyzDy1vc880I3LPCtGBTxyoqs8yYTSO6Z5HbyBYZo9AbMUPdvKDT0LRws9
         Kxb8vGtZKz2NsI87EkkUu7NgbLsvmNQ8jR9VPFkPFD0tYJw8Ng2IOzvRjzuFAxk9
         IenEPCvQTzyfNJw8dIyrvKF1Bj0tDDe8qjenuqd6nbvkYK48GbiMPJTNzDyhSqI8
         XsQcO2sBCDvFfYk9Ipz+PJX5hLsCfTA89v8MPaDBqDtdB027dc0CPdeOozz6HzG7
         YCWgug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2RLPOhoG2rrbs9U5u1crPOVyxTztW9q8
         EFXyuy4qCruYo3Y5zyskPZWHAjzLVz88xmHkPL7ydbzOTKO8ZNo5vFq+srtl4Iw9
         PnVeO9pDmrwgtA+85ICevPjvEjuh2Zg8M2PFPMMgojzb+r+7EqZuu/zqZbuVyQe7
         /zs0PIfn6DzOkaA8hUDfPCtGBTx5Ioo5s1ylu/aMDTpx4+g88xiMPDbB1TtYEoM8
         zqyrvII4mrxXpks92Moou7NgbLvSn848sWuJPBnXnjyyTxa8pI8AvNwjzzuCnoo8
         0uRYPCIkXDsI7OY7wg1rvKG+cbz+84s7KTwAu6d6nbve8YU8AL9xPB0YijyYNFO8
         0JoovBuZLjz+Oga8fkm1uz4OG7wShbq7pvScO3BNpruT1sY6nnp1PIO1aDzyxQ47
         44MDug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgIx+AOgwABbw/yv47uP6ZPN+t3jw4+wW9
         +zCguy0EdTvRj6+71nYAPLEIYrtyMhS7if0VPLQbbLx7G5S8C99YvP4wYLxf5gC6
         IR/xPfr7Kbyx3E+8nD4pOni9wroGmcY67jq5u3Kgsjzb+r+7EqZuu/zqZbuVyQe7
         dfsJvIYYnjxTmcQ8IIJBPLeYaDwJTRS8PKbIO1ZPvLv0sVq7E9+Wu6CcdDtVcy48
         bM0tvEqNsjk6ojy6NH4vvLNgbLvOuYU851YDPOIFvrqjwCq8smfrOzLbyrndzqq7
         UZN3u5lIgLrJq8s7RXy3u/5UFDzu3ps7w4wYvKd6nbtjfkY8wNzmus46C7pk/oG8
         nookPE55Tzuduy28aP+7u4SpK7zI72K7Mx2WuxUYTzv7WzK8w1nju629Q7yQPSy8
         RodpvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgr0OOOkOX7rv+qN47df4MvMArILyiwBk8
         ZgXoOzLkjblE5++6CbosvJCVTbwf3zK8Ab1tvA2XLTr3OVQ7wdvgucHTYbr9z567
         4BOauSGcHDw4YEu7yDNhPNI2O7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grw2i5q8CKvTu7eYaDz8zBG79DfTuoSyxzrCWAg8xR4CPDvkKjxS+Z48
         uXIGvaGQX7vex3K8X85Ru7NgbLuuivQ819R/PARRKzw+/nu744LvukhfLjvbxso8
         WFunPJ8KwzxKJec8mpcavQjabbye2RY8z6TPOqd6nbuYERo9AFfoPOBquDxh5JS7
         Ot/dugdEQzs7GaE8oGOHPHOqXbt12JQ8X+9kO7HVgzpNV+e6JR6wPEYetzxPlp06
         tEj/Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgkFohPKGeFrxhcak65OdlPOqRCD0fDpa8
         srf7OpzWFDxshwc712+IPQcXoTvyY1U8MxsIPYFlTTyM6qy8rHZmvOq/T7xHSU+8
         fbNzvEm3cbyZrSw9/qsAvfjvEjuh2Zg8tp2IPahs0bvb+r+7EqZuu/zqZbuVyQe7
         YaFcOTYs/zxwFKg8Je8QPaH1pTwUaT88b6HxO4eOkLpRX3496dAZPWf7CT3uHTk9
         +WgCvSH8dTy8i5m86rDZu7NgbLuuQA09mey7PF8KHD05qE88hLYtOxRCYzuDpy49
         sQTfPNTf3TxyHug84sb2vNKsBztid9u7tTIQO6d6nbv9ifk8d5yMPEO95zxpHq47
         MaOQO5ZUDzu43IM9C+YpPXOqXbt92c88YCn9OZ/SuDvsnwu85oMdPJi1bDvePhy8
         1ceZuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgMds0OeuXEbzFGBg8fQnBPN+t3jy2jMI6
         APEcu2aJgjuHAcC7yw6gPDswOruwIxA6pH6SPPgPoTz2c3u8WedfvOJqH7os3Xo8
         XFPpuwQloLzgURq7Y1vju07OMrtL0lC5kN6dPNKLujvb+r+7EqZuu/zqZbuVyQe7
         7T/Nu75sdjzHo7q8YbuePGKDtjz3DB26SIyhO5pkubs/0YU83qtAPJV4TzzTse48
         UUKtvMj7uTzWNtk8jbsQvLNgbLtmagc97n0lO5+Xajwg4aO7+q2GO+/MpLuopeY7
         lEjLOvnC+jt43sc8qyTMvLO3HTwzHdA8d64mvKd6nbvnFgM97Mn8O1XrizvB0Qq8
         ZuOdOzcthbuZFq46ad/WOuLpBLy3KAc88e+WOyabyDs0lwC8+xbrPLWtpzwsQAy8
         FwNguw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg62QvvJWWCjwQBGo5FsgKOxREuDsLJoi8
         8D9wu+S9lbzmo7s7su26OzxiQj0YMww9PmWZPCtr3jz87GC8BgQPvEoSMTuvM4m8
         HftOvHDTSrwCXwg894LOvM4AgzoGmcY6TRNMPdKLujvXptE7d8LGPPzqZbuVyQe7
         /zs0PHlbrTxnOws8EzOUPEkehjtb+OK7OJG+vJHcTzzSvnU6cnpLPBeYwbrmljs7
         JDgRvDKQjjpSA4i8626XO7NgbLsicws80uqLO0KOXjwAfJ+78KYLvVoulDzVtro7
         mHVAPH+IDLoQ/4A7sukmvOMEUrxaKIa8/drAuad6nbsPnD08Y9O7OhcHXzyC3s27
         U4XSvJjRhDzF8WY8A9ypPE/xpTsvJM+6hRzhu6JNA7zcE1K71u9nu1VpBzv9BW05
         0yWQPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgosKAO6LOFLzfNM07KcpyOhREuDtcIw86
         WMccPS0EdTu4uq86q8ymPGpYLLsfeUQ8m1iDPBPWYzzls9O7ryM1O3cuvTsUH/Y7
         hgpGvP1tbrwgjQ+8WEyNuqvyfrkODa+7Bpu3O1XeGrtZBss8EqZuu/zqZbuVyQe7
         7T/Nu6iyzDzIF4C8pe6WPLeYaDyATgc9Wsn4OpK7o7tlX009L7oKPRpGqTxy57I8
         27fcuyJMCjxmCrU72pvsOrNgbLtKPqM8gm9WvL7fBz2hLf48sTENvEwcnjvwuAc9
         /9bUPBAUljyZ0Y88cd2xu3LB47sb6xY9LbFOPPu5Obvam0s8FcdlPHADyjxfIA09
         b018O6L9Rbxcx/A7b+lsPNTuGjzT/p08/NjvPEZ4nrsHiyI8a6JEPS0qCz2dz4E8
         odqxug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAga3p4vEWU9Txq3Zm8Tt2RPeo3rDw4bVm7
         okD5O2B5dL0oohQ9X+N5PPT9OT2tU+w8IGPxPEquH7tubRo8ZlwXPMM/MbtNuPK7
         eT4qO66obLts1UA6JbBgvT6yFz1N83Q9GM2+POANVT31nIo907YnPjGcST1212g9
         fCEXPb0ioLrFCsy7HaK5PLeYaDyWEUs8/2rovLaRizyrzE89myopPWv1iT12Qw89
         RMwXvIGGOLwtNeQ7B2EUPQQJEjyHSBQ8nUPLuxoOEj3W8t48yYKlu+JAqrlfQhk9
         1CbqPFIpzjx1gLI8bApHvPStdryg0+o8iP9HPPu5ObtZFo08EHJyPI/U4DwYFAE9
         rfnru1czMrv/p1M8OkaUPN0IpjyUI5M8HBhgPBCG0buM5Bs8cbiDPVAWND2lHs88
         akyeuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgEdQFPKkPj7rCFcC7XYS6OxREuDuq0xW8
         7/VEPLWwMryyD5w80W1kO2yMAT1Fwik8NZifPOw/oTuY8qo7/Ux4PASZhLskZKW7
         MG4vuyVyA7yB+n+7W7sHvVmFjDx84l89ytYqPGMhgTwj0pg8OvyjPVULkDyVyQe7
         2lNDPS9aXTw/0Ym8tjaMPB7ahDw19pE8H6jIu/bVbjzUO7A8qcfyPMK1Rz0Zp/o8
         g36fvFFTdTzXbom7Avw2PSVbPj3ks788YGQaukTL2zx5DaY8ZSqNvGOabDwsty08
         bISGPB/mvzy1cCw8vXUIOmlANbyvpx09mwu4PGQ/6zxsG4Y7eeuwPEpWUjxnpvM8
         pJtXO925VrypBJs757fxOwiL3buEa5E8TQAGPOVIvLwOXe083Ty5O8xudjywHOc8
         GOncOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgRwIuuRFbS7wYK1o85OdlPOo3rDylZ227
         2r7uO5yORTwRgFq8gSrcPJwKSz3nsMk8SQibPBTyBjwGlaO8+lpTvK/hELxyHDA9
         Xa3au1PJarxHPfC7JusNvPAegrtbsw+8M2PFPAdEQDzZO008EqZuu/zqZbuVyQe7
         dfsJvEkpoDwd6y6882yjPCtGBTyrAZY7FudxPCeHbrwLA8A8EeXLPJTNPT1nTAU9
         GegdvJDCVTxGwmQ9+d4iPAQJEjzP62o8QQkMvM/ZsDyW41U8wX9PPGiffrwoC9w8
         bwziPOcLcz2c1zU9bJOrvCqoejxvLoY9pp+9PBFRPj3tEcE8I1UWOxTHwTwbCUQ8
         mukGPAY8rbtqyc48+V7gPAv/7TzPREI7BwkJPPrzKzzdkT285S4WPGJisDxqeYw8
         rIAJOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgtIkSO0kiD7x92/A7fs53Peo3rDzkcOw7
         vhm7PHsRajtwxji79h0JPfrxNTwMlhw9CuYnPRR6K7x5Cw28vqSvuyyLrTxSpMO7
         CmStu3RbG7wbF488aegEvR9X7DuYzfq6q3SkPBPmlz3ntik+2KxVPfzqZbuVyQe7
         ykf/un40YziBKbi8XG4JPStGBTyxd+88CHV1O8qRA7xsZjg9YVExPZRVXz1QPBc9
         aTHFu3yLhrwVURs6uIRlPCVbPj0aYXE8/cIPu+vHFz21PPY8vNVruvG8j7yZkOM8
         ue20PF5XCz1fTZ88zD23u8JqZryCNwO6PEoHPFJ6mjyNgAE87VIcvHfOlTzWO/w8
         lz9+O2WdAr2Kp7Y67s/Luc3Oc7u24Xe8rnMKPUAY7jr3Cfm6ryQhPVsADj2dz4E8
         sY4YOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgv7FZO+06E7xE+do7zEa3POqRCD0dfdG8
         xEroPHyOczsAISe6b+RfPbtTKzoNLoc8ZE4RPeo7SbxxUpe8ZfnDu7wVjjwVPkE9
         QXwpvMcQp7zOb8u7QGENvVjjHjzILAk85ExwPWMhgTyPOv08d8LGPPzqZbuVyQe7
         ETgbO4ikpTxKOEU8DagLPaH1pTzcstM8Co4gvOOxdTw/xRo9sbm1PGGlgTzWK348
         zvkVvJsia7xHBw49kTG2O7NgbLv+Wx88ZiRRPLhYsjy7Jp48Y9d4vLuXjDz4SB09
         eXfdPOUMyTwnya4830F/vGZih7zchNw8geIqPM7Qijn1s348rsWrPDHo3DyDDgU9
         sXtFOl1BVDsuLDY96NrwPIHkjzy0cok4icj9Ox0BB72KFSo9qldJvN3yfrvGipi7
         YyTzPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/PLdu81QHrw7tIM8mdykuwyeDLrGAwm9
         K5S1uzZPjzuI/Ta8/oKHul/SyrubDDe72WfDOzXJdjxqUIM9vwc/vOnxc7y2RYW8
         QNxnvOonkLz1gMO7ekUbO4pfZDvp/6E7yOvtuyUacTvb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj0Ohso8RXZoPP8BhLyVAqM77cbbO8diq7w1Fog8zuv7O2KWxDrCSu07
         Z9p1vAYrmTvP75C8Ya2wu7NgbLuEnjw8blvcPFHGFzwsuRM8bKIdPCtE7Lz54Wu7
         TMXlu+WBFLx/gwW8jRuUOzWbPTuaBZ28W84XvKd6nbt4cqq77Z3VO89c8LunEzM8
         WfIzPDpUFr2Vuh88d8QiO2av87urby88yyuluxU4qjs9RkS8NErZOvtbWrvFGnG7
         qcufPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgjBvhu1p32rv5q1Q8df4MvMArILyiwBk8
         cqDBu601MTqsiAC8zVEkuwooQzyzQwM87S+SO2pVlTyiOYk8hMlJvPmJ2bt/9oM7
         mAoMvNjyYbwzsxa8sWJ7u/jvEjvp/6E7c/PRO1XeGrvb+r+72KxVPfzqZbuVyQe7
         ykf/uhS8GrymVaw7dnm/O/CVA7yqDB68XjW3ugmEt7vdNg68nwKxu0Q6GLz8fAC8
         ix7nO8S5NTvwdC882Moou7NgbLtWm767Z38ZPF2CA7thiuq75dQ6Ohdf8LvKyCu7
         fKWxutGsoLvB5de636Q+ObGHNjsh3pm8lzwCvKd6nbvZglI7MddyPN5SGTvtvgC8
         wYZ+O5NHyrvs9jy8ArI0vM3Oc7t2+008FtSTvCczObuqUyG7uLUcvB4aEbvD2827
         f9ifuQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgt8MNvOoixbtkdWI8QPYfPdro9zyNKVG8
         281BvAVCbDsxfv27g57xO8txUjrs06g6atJ7PN0UbbsqRSy8EFnsOYJ3YLzqRYO8
         QetQPA24gT1yQCW8/9qYvD7hoDzILAk8TvnLPKhEHzzb+r+7EqZuu/zqZbuVyQe7
         ykf/uvecCjzV3Qs8kn6IPNK9grtO/Du8qYjHOtLx5Ls/P5W7pirROcayHjwyC4s8
         frVSvNm4crrCjEK86rDZu7NgbLtfOAw9XjIPPMU3bDuDHGW8XxIsOsG/trupYn68
         cBVqvOhcJ7zYACK8RowyPAqYeDtBG1K80fwfvKd6nbtryfu73864u8ZsSrwYe/i7
         O2hbO8+c0Luf1iy85QwyvGav87uqQvE6wtmCvJlQA7sYkIS71CjBuz8/2rpglgG8
         5Yr/Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2+1VvANSdjxaIZu7df4MvMArILyiwBk8
         s7YTvNBckbwwUMI7tVhIuy3sxDz7Syg8BiSrucV5Zzv8h7G7WciaOoWKLzzj0V07
         rmz/uyhLHju25xW8sizcOni9wrqYzfq6yENMOlXeGrvaX405EqZuu/zqZbuVyQe7
         8IiGuxS8GrynMJW8EIRsOx7ahDxIcB+8U0BdvGURGzto5JW7fk7cus6QLbzKQ0C8
         NVUAPMgyiTyi8Dm8q3oGvLNgbLs0iQa8PXn9OuTx/zrjbiK83KDmu9pbijoZaAM8
         oVYYPPTDzjvG5xQ8cd5mvNJgRTyW/Q48w16Zu6d6nbuxAY88lNk5PFayUjzTclW8
         rWrGvH0PMDzjTSO8ITaAu1BCsbvOzEu8ITDXOh+7zzu6p9i7ih27PFI4gDz64I27
         GJ9GPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfCCwvC4ES7xkjgE9u1crPOo3rDyh/Qa9
         cqbEPNJGEDwhgk+9ElDCPGJbCzwaLi893jSlPH856jw4Fp+8mu9WvBVjcrzNmoW8
         Vw9YvM3DhLzxXN88tMCdOQl/ErzEySu8I4aDPOltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvKiyzDxGYcw8X6+ePP8BhLxvOlU89eN/O+KOHL0bBU07YCQUOzYmNrtOels7
         3Jfyu1j1iTxBfW+8kHP4u7NgbLsFU8Q7Ic10PP/4ZztUhAQ8PAqDO5hGGL0WZwW8
         7owFvIbVNrx1bym8RGoGPKM+gzts+HC85yQrvKd6nbuqNxS84oEjvMZDJLxBuCc8
         tThzO/84Cr0z0go7CLaeOieFFbzTYAc8P7CLPC8fazs4BiG9gLmfO61nwjrFGnG7
         sE/JOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgcYWOvOGajjyx4Wa7VXmGPGgvFT1iuAe9
         XvyDPEwYcL3rweA8a2o0PMxloD0318U9s7CyPBAPeryngqS8RvlKvCw3Y7wBBjK8
         tEPaPT0unjwT/lu8S5G9vDDgIT2qEd88k6odPJGK/Dvb+r+7EqZuu/zqZbuVyQe7
         /zs0PDD+9Dz7O8Y8Xq6oPPbMRbw48p88YIIpvfxSIDuekfQ7qDZePAlngDsJZT48
         nN60vOmThbyYU+y7wPf9O7NgbLuWrHo8icycPBjCWTweLbw803mtvClxwbxzasu7
         YAmfu6PVH7xoWgu8jQWeO7l3Krxov5U7Er/Bu6d6nbsgwtS7iJs7vCKw97tX+b08
         jxLyO7aXOb2neBi8xL82vEXp3bo+kX28Ki48PFB6p72f5jI90IhIO5PDHDwiZ9C4
         +0OqOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgdod+vNvMCrzgCbc8GoStPN+t3jyjHwi9
         v3HXuhS1Nzu1o4K8qaV3PYVInzzbIi89kQUFPREVfrzA3Q4+UV0yvDBheLyoE4q8
         cthvvH99rbzjOF289AtMvOpScDxszoo8GiIEvJCNZT3b+r+7EqZuu/zqZbuVyQe7
         8IiGuz5Cizz15s08qEwEPdK9grt108Y7qjUiNaOIsrwZz7g85ks9PP8QEzvvjw48
         RiR1vJeoBLy7y5i84RwgvLNgbLvmkZY8hcDNPMlYejzvs8I7lTXvukAPq7zMAqs6
         /umBu6y+8rtFpM67wusVO8P97LlHq4S8J48xvKd6nbvGfV+7HeQXO5YoO7sM5D+8
         Cqtdu+weP7t9o4o8RadCPPMdm7suJb48vgLoPI1QkDuudB69dj4EPPAlOruq6Ca8
         E+bluw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+PfTu+bWFLzGD3k8KcpyOvQNQTys3Qi9
         qH2COvTXzjpwZ0C8x8j5O471jLtS2OY4FxNMPIM9bLxt6Xi8apaLuw6txT2jO3W8
         L+ZfvEw3lry/GEy8b2mRO0pG/LsODa+7W5PTu8Mgojzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBHDHj0p5848RH+ePI8NAbvXc048fhFkOwptlLzXaBc8920XOzYmNruDsxs7
         cbp0vP0xO7xA9Fq84RwgvLNgbLu9Wks8mAYYPL0TETv+02g8hF3XO4s6wLw7Xyc8
         2cC9O9yB0bqh14w6CQ3ku7VQpzrOTJW6q4jBu6d6nbvlrrE7PLuFPCMcAzzVd+U8
         +B8GPAj+E73G5Jg6Bsu1Ojed6LucA4I86ozMu6qhCzzpT4G82ulaOTiTlrr46Ra8
         6VM5Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgwyMHPVHKSbxXbXq8df4MvMArILyiwBk8
         wsbbOhDt2DyAiJc8r9Fnuz2DpTyWhpM7XXoqPP02wbswBoW4zZ+iO2YZAzzPsXM6
         gIQquZEPPjv09Yy7pnEsvUyEDT0qplM7T2NUu6hs0btZBss807YnPvcwhT6VyQe7
         3NoPPhS8GrxxT4y8XGIVu48NAbuXVV86CbLqPBhzpjzNlpq76Ot/PPzaP7wxJ2C8
         7mVqPG+0Mrxwp/s7T0MlPrNgbLtlimy8Tb1+vB5zg7tzm4Y7EmmpPIOyETvYZHW6
         VpJAPHb/7ruOihi7gCEYurI9ObzZMlM8kdXuPad6nbsrRRM7saQFvE/NmLpa1hs8
         +Z2pPGjsnbsndtE77GorPCrN1T0dlQ87kvQiuc+F4DyTDoo8X9E0u2wVqDw3LiA+
         Cx6EvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg13oBPSscRby772u8df4MvMArILyiwBk8
         8+koO5qg0Tw3wpY8zJWju3GlXTxGSPQ6tQwfPHDB+rs8U0K7OY8hPPmjPjyuulc7
         z+aPOjlBxLuOWmi7H9stveTcWT3W5KY8dbIfuyUacTsj0pg8EqZuu4rL0D2VyQe7
         OFr8PRS8GrxPxhu8X2Ksu7IdWDi5PvA6UCDuPHc9rDyzluy7Ph9CPPzaP7wxJ2C8
         7mVqPCAWMbx4uBk8Xl4aPrNgbLtlimy8GuGGvNHiBbzo0pA7ZDUGPRGrhDwCMBU7
         h++cPIbVNrzkwwi89roZPLG1ibwVxN48fhorPqd6nbvCNwK8qfGRuynflbrj+SY7
         8efZPLfMjzwASok8iBifPAM5GD7MI3a6i2PmOte/9zxVg5o8iq6tu2vygTzv1ys+
         52grvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgeVz/PAUrPrxiHm28pqN7u1KwJjuA3/a8
         v5rdOce/wDxe4Ig8s+kOu5qFxDwiFUE80w6GPDxPOLtdRoE7xvvcuizkGDze6x47
         C8ZIu9no/7rlJ4q79lM2vTfJHD2h2Zg8c/PRO6hs0bsQt6M92KxVPaqWST6VyQe7
         uf7YPfD3Oj18EKO8CgbUOozOBzslsIu71gdzPED2ezwx/fq6MEqKPBeYwbpDkp07
         5KWjvAPVTzqxq7G6x3TYPbNgbLvgAK089YUXu0MnTzuOEr2796aRPCg/nzyiyyc7
         G92jPJXfmrtbNdI6Sxzcu+UsV7zR8T887BQJPqd6nbtl+Aw8AKEbu6qioTtGST+7
         g2q8PBiJnDz4NJe6e5ecPKDyIj55JTy8/xVXu11eojyncWY8dVmoOgR8rTxsDP89
         /7NKuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgdWYDPVF6PbyOo3q8zEa3PN+t3jxfY2+8
         9kPPuXFhvzxQr4c84CWXO5E9CD0pwuo7wsOiPC+mGbxaaRW8T97fu5hu5juFIL47
         v4qFOwwTyjzqpta7NwlDveTcWT0GcF08yENMOiUacTsj0pg8CCLdPUz8aT6VyQe7
         yO73PU/tgjzr+/C6TokaPCtGBTzX0Y27IvlxPO7Vdjwo3y47qJWTPAZ3wzvFDoc8
         vRCcvIEJZ7womwM8L1a6PbNgbLsE4tw8VvaqO9eXdTtvxvS763yaPPMEmzx+6Om6
         zwGqPOUtr7t/xWy7+VUaO/mjYbwdh4k8V77qPad6nbtrScc6znuAu4xh1DotAya8
         Q6sVOijQQTxgS1O7lsQHPBFTZD3kZvy4ZvjHOYuy6DzBNY48XLisOgX33zz4hQI+
         V639Og==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXVfyPGPWN7wCdV28df4MvMArILyiwBk8
         ZqAJO/0vvDwkMY88AYyBOQGK9jwZVy08x2+NPJQLI7ypM7u79Na7OsT3izy+dj08
         Rw7bO7lXtruEKg28YZA6vdwi6DwGmcY6Bpu3O+ltj7sQt6M92KxVPdfIdD6VyQe7
         lBASPhS8Gryf8QC7IYfnubBhJjzGt7I6PfvnPFG5qjz+Qu26dXq6PPzaP7wxJ2C8
         7mVqPKS2XbxgWJA8pgkSPrNgbLtlimy82lUZu9oVSrv/XLq6DWcOPRms0jwx0wW7
         lkzsPGBAObwsGzK8VQUVPEdBk7zbZMY8jqM0Pqd6nbudi5+7ncuruiDKyLqi4yO6
         yPLjPHp/rjyCFxO7+Ve4PP3dKT7xeLi7AQ3YOmDg9jy7Kpo8diI8unRJ3Dxb2wE+
         IdiXOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXp45vJ/plTxBrx68HPG+uhREuDt9ngW9
         KLGGvCCfCDmqyA+74SQwu8uugToeSaK7ToTEO4ZyXby0pbi7EOIpPUCNFT1VRUg6
         UW5YvNTRobwMxl283mwKuwX3WzycWUE8yOvtu9KLujvb+r+7EqZuu/zqZbuVyQe7
         dfsJvBxcFT3Ez7E8/FEYPLBhJjxyVC28h+6kO4V0/jt3e5k6+/NPPCY3ADx2PP07
         yrZ0vB/YhrzFtAU8aO3yPLNgbLua3Bc8T7grPPblFzz0nyO8cYFGPPzKgjwlBaM6
         4nawPP9gEzyaMys8WKXEuw3nVLwY0Vs8paGPPad6nbvO4zc8qiDUui9k8DtutoO8
         Z70pvPyspDsR9xO8z0fYOgiL3buWyHa85S5/OBDJ6jzRcI482GeGOxxg8zz+uOc9
         1R+fOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgBoMrOm7VhroazQo6/Fw4Peo3rDzW9KS7
         QrX8OzZpSrwfOSc80go+PYZwjTwMZGg9njsPPWbwLzwMtyK8J6+1uzWbLrx9pKa5
         Hye5PEDQwbuO8HW7MjQQvXSHCjwUKPs8kN6dPFhOPD2POv0807YnPlULkDx212g9
         fCEXPVJhNzvh3Bi8LLD+PLBhJjzsHrU7E89mu+e/UjwKTg09WmfyPK3iAz0G6648
         CmegvGPBdrte7fC7k1ImPeB1kj0Al6U89NaCO67s0zxNn6Q7eJI1PEPkDTzSCcI8
         RrQAPYIj1jzoiJM8c3ZOvFhTXLx7u+o7RRKTPfpWdDyZE448yxxVO95mkjwqo7g8
         bdHTO3OAV7xvICo9MhvSPFEo4DwPZeA8fNC0u3CANzsrG0c8+AmHPPcF7zxMMVI9
         mNpvvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7O/3PDnZJLznOnu8I4/hO/QNQTxzK/q8
         mNdnOkBOqjyefpQ8jlCcO3x+Ij2FeXU8+tO2PL0jc7zOJZu7Es59uyZDPzxnNuE8
         2mgAPCjCvruIQCq8RTZAvVlWAz29LNo7GM2+PKhEHzw5Xsk9OvyjPYrL0D2VyQe7
         iuXCPYikpTwd/xY8rA8ZPDZ9Rzwo07S7fG+JPINiXzy0ILY7vPu0PMKPyTt2PP07
         uN5AvDKbebzDCBM93uKTPbNgbLuwUSg8QK7aO6ZCHTzKJBK8tCuIPH6bijwHk7Y6
         HFG4PCisNjxdpUw8IpTTuz9LgLzlFJc8a5imPad6nbslljE8I190uW/kuTtun3e8
         Thg0vMwSzztKjBS8E5LZuxWGR7sQho66M8E5ukSB6zx8zYI8SJsFPCft+zylud89
         Diupug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgV7oHPc9OQrwCMoK8df4MvMArILyiwBk8
         qmYLO5gC1zwtXaE8yQwyurAX+zzYYi48+NykPO1JTrxRk1S7s6cTOqHSozyDSGg8
         xWkVO8arybuJSAa8okVHvRQ8Nj3ILAk84qCxPFXeGrtiBe89EqZuu5T9Mz6VyQe7
         W8ysPRS8Grwfce86img2u7eYaDxuspU6L+3tPE1wqzw7MKA6tnziPOhd8rpwz8a6
         c5CVuiEombw1PdY8t+LuPbNgbLvBigI79+/+O/+PyzrpJtq7CwS9PFEtojxsm3o7
         f+bfPBkqVDzL/F08L+Seu2L6h7yWk8s8JS3RPad6nbvWojY8DDBnO+q0rDs/gwu8
         nsbAO+44XjztvPM6xmB0PEIAgD2Tjx88EPo3OrW48TxYkYw8tLzkOmYt/jx7ueE9
         u/78Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgS2YEPQBaTLzUSW68df4MvMArILyiwBk8
         PnLgOo6Q2TwLtZI8U9icOZEnAD1GKSg8WfG5POBCVrw2T667stM8O512xzzL9H88
         /+cLOYQJursdXTe8apFSver03TxL0lC5WMwQPVXeGrtu/S8+CCLdPbf9+z2VyQe7
         OqO1PRS8GryUE6k7f0BeuB7ahDzZCYU6Pgn0PCw1pzx1hu229xDgPHGEKrwWUjC8
         e0cXPKSrlbzGvtA8bzf3PbNgbLuVyNK7/O7mOyWm2zjRIZu71ZLpPAUnsDy8htI7
         pJ0GPX2wcDzTrp48OFMYvJ9PjbzHn/U87v/pPad6nbspqZk8yDThO/U2xjvAKBW7
         QX3HPP4/ozzFoYw7sdLqPGR5+j3M4cw7wxL9OUnm7TxhkZc89x7oOsDB/Dy5Zc49
         gZgEPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgnvkzO2thPbpv3tC6hY8HPeqDczzcvMS7
         YxDEO50TObyeGic8ToBRPUdQ0Tw5Bpc89s0OPfxKMLxN7G68pwD7usRM5jxiena8
         LKxRvCLxZLwaReg88H4DvY7nmjtvhnk8ZhcUPdGOIz3aX405EqZuu69v5jx212g9
         O97VPLZNTjsB3JK8qtv+PB7ahDz9oAY8FJuGvCyxRjxx6As9AX/wPGiZAT1M4Lo8
         wv6XvJZodLykDxO8qkewPFJi3z258ps8dJtaO5RW2zy3vSC7Y0E5vC1W+jvXR9A8
         wd66PHS/nzzjJYc8vT+LvHU0YbzhERg8s33dO5Dwyjx93348QM97PBK6yDza9CO8
         fMjivPp3ajwJqz887J2kPL5lFTyOYBe7y7pkPM5tfbvhUes6ILuwPAU5lTwQeoQ8
         uIqHPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgziz5PKvhQrx2e128uMNQPWgvFT0Yiy+8
         8Iy0Ot47yTwliIk8pWBqOlfVDD1ZKnU85Fe+PPLocrzhAcS7MISruainwjwfP4M8
         phGdOyFcSbtPaTO8G69IvfjG0zzp/6E7L+sGPahs0bvaKR0+d8LGPPKXEz6VyQe7
         OqO1PY0Y6DsDyLw7/BqFOt9nlTxuSgu7onjQPI4BhzxZr607lpfYPPF3OD3eJi89
         tvFivF6MJrxEVIA8bjmDPbNgbLvAJbM8wYTBOrgLkTtCU5u7RPL7PIkFsjw8qgM8
         0S4PPRDvyDxJ+vA8bt2TvBxQjrxvbPU80dvXPad6nbvhofE8B+sAPNagCTx7UZ+7
         rLSzPJAvhjzBcgs87T/iPBKZoj3Pqo07wfsUu4vd0zytNoc8TR+eOypO4zxqFJ09
         GJmquw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgPOfXuo4+Yrv8c6Y7acGjPO/8kjzSRiG7
         okf6O983FLxpaB47U/3SPP4SiTzR/PQ8UZ7jPJl23Lp30z27Ct1PvIUruDv8Cwq8
         28WUPJ758ju3L+259AtMvFafwzvILAk8AAM4PJGK/DvaX4052KxVPTGcST2VyQe7
         BlOUO1y+NzwqZ068M8W9PN9nlTzDTSs7sGa0u5MaKTswgJ48u1u0PC/z0zwMBJM8
         n2fcvIwfObtSI0c8VrPKO7NgbLvoI5Q8MHkSPHv9lzyTNnc6+uk2vJ0gJDx+0dM8
         f0DJPIlk5zxGEJ48lCSGvM3Ja7ynzMs8OzNVPL/fDz1RMX88SBD5O1dJyDxuWwy8
         fFZPvBfjGjyMwB07OTZdPFubBDuTxGQ7Iq0mPOxrZDsWrgi7O1IuPKvkkjyQtt65
         jlG6PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgNTnZO9ursLu13c83L8zKPGgvFT38/AK9
         X1EYPOuYZLrwQQA8BsBTPWNEgzx90Ww8ckPdPEdRI7xKC5+8JwdqvEI8gLz7FY28
         /TFrvD6KaLzDlJI92yjUvCGbRzyh2Zg8TvnLPHKgsjzb+r+7EqZuuwRqHj1212g9
         /dSgPCBnpDxhpck8kRrYPN9nlTzR1MU6adiSu3hXhjtbvD49uAD7PHXazTzTse48
         DUG+vA88irzVoZi8L4E8PBuVrzwhCKk8j+6CPMSg+jz01KW7980kvO5qwzsjWts8
         SU+dPAx4gzxPLZs86tWPvJm6dLzRUrQ7s5txOfQwBD3i0aU8255gPImdtjzsdSu8
         0g21vGf4LDycdCc85H8hPKxmx7u7c7a7XD3MO7xIiTs6t2i7Jy75PJaLvzyLGSQ7
         r2QhPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgmYf4PIvQPLzkz2K89dbxPOVyxTwBJWO8
         93b8Op7cxjzom488YH+UOnWeCj3/53Y8j0rHPJRmZ7yNfmu7h5RDuHjSvzzyPqs8
         rbWQu4SNLrtPRUq8U2M9vVNtCD3p/6E7IqADPeltj7t8ijw+OvyjPUUAkD2VyQe7
         OYZvPX2JGzyHAu07KhskO6H1pTxN7k06jPTpPLlesDyq4cU62HjzPK6dWDwvbDY8
         IyT6u63rm7yjuuE8n//KPbNgbLtd0rg7iqMqPDAiwzrqXE67CKwHPcCdvzzcDhU8
         6V0aPVS9yDw6kN48+P4qvN4kjLyivf88zULyPad6nbvtJKs8b6bWO3Zh8zvbao+6
         ebXrPDA5qzx8eO466lMAPaCABD4hSBo8GzvtOZ7F8DxZ15k8Pd+FO24KCj172Hw9
         NDVtPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgSmsXPfRVMrzOpKW8df4MvMArILyiwBk8
         3pX9Ojgy2DykNMM8X1wcOrfwGT1/Vw487N69PP9ZSrw6+Ui88CeIOyjPpTyZbbM8
         Z41HO+14FLwYJiu8TzdYvTfJHD0yQyU8PTYKPeltj7t8ijw+CCLdPVyZpT2VyQe7
         mx6bPRS8GrxMAfY776GUOmKDtjxAw8K6NVnUPPMHmDyR/xU8MFf+PBjOyjyHOhk9
         NqShvLVZLLyJt7Q8VeZRPbNgbLtEPPg870LSO5Rp2zuHLEu74fULPZhLwjwLDAw8
         K9EbPXHG4DywqQE9z3M6vL1jibzE6/k8iqbqPad6nbsw18Y8hbbIO+E01DuqljO7
         nATYPMQklzz4gic85S0JPWTOzD3d3SQ78xb5uvof1DzTiWk8Gh44PHAMDD1Plp06
         XGjUOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgR/MDPWawQ7wR8HW8df4MvMArILyiwBk8
         Z5kIOxBwzzzJTpg8IK3Bu82SCjx226W6Lc/lO6807LuNL7G7iqadPGu28zs9CIm7
         TtAGOzKW6LqlxdS67FIevTfJHD29LNo7vqYrvOltj7vZO008uklEPpT9Mz6VyQe7
         TEYUPhS8Grxqonm8EJYHvLIdWDiP36U6FsntPKKEqzzFQhG8N0gCPPzaP7wxJ2C8
         7mVqPPYyD7wEDIi7Xl1UPrNgbLtlimy89Di4vJafOLzbFr07Wa4DPYZsYjwHkze6
         fcNjPDILLbyC4Rq8U3+tO3OuhbxLDte79GhNPtJl8jr8msy7V/gevBQkartfg4A7
         EeDPPI9xhDyGL0c8BzyTPJmXND4MM4y6Mk8ZOmyS7jxqt4888mEGvFfxGjyDKGY+
         nAqkvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgblMFPWlsSLxepHW8df4MvMArILyiwBk8
         HXXdOimK0jwaI5Q8FNUEvCn8WbrZZpu7fJY3u3qVwLuvQAc76SEsPH4WlTvt8be6
         mhBVO5dYADukmrW7Zuu3vPjG0zx0wG27h3oevKhs0bvb+r+7d8LGPF7OdD2VyQe7
         yO73PRS8GrzNVIm85DdpvCtGBTypxEQ6pyDtPIyqpjw5QkG80OzSuvzaP7wxJ2C8
         7mVqPFYCCrwUrsO5ZbAaPrNgbLtlimy8XUzWvNSkh7y3QZW65TMYPawz1Tz/IXi8
         xSfGuWUaeLygLJC8OaaaPNS5Pbwn9gq6JzwaPqd6nbtnBpy8e/T5vOVgk7wXwLK6
         q6blPNBbqjzrXkK8kX9xuuCHFz7ufsO80HxwOlZ49DwZeJM8tyI4vDJHl7lhLh4+
         v4KYvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAghFaquscEMLwNHk08df4MvMArILyiwBk8
         aFggvFe+EzwhEPy7I4HBO14Rlbt3ztE8+wREPAVZVjw5up28O/sxvOgVYrxx0MQ8
         Y4MBPSf8l7z5Fli8yCakvGdXgjxA+8I8dUiXPBOhkTzXptE7EqZuu/zqZbuVyQe7
         ykf/uhS8GrxI/Ru82HJ4PPCVA7xYlsG7CyaYO9UJGrzw5vm7wrfGu/zaP7wxJ2C8
         7mVqPAHa+zzPRDE7q3oGvLNgbLtlimy8IlgmPD89nLuKct+7AAwVOyvL/ruvNUO8
         UJl9vBendrzfE42817uaPO0emTzLPpo7C709vKd6nbv00Yy8Ok1HvCZjdLzHMgu7
         PyAmukZclLuHLoi87vK5vISpK7wUq9K8MohFvMtmADzkKju87mIKu88V4jr46Ra8
         STOoPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg46M6O/EzArzcLMQ7GoStPOo3rDzejgM8
         vpUQvLgHpzuCy3+71qPRO2hbortJUmm6LTWUPKcPtbuy1YS8nRNJvAxchzyEq7C7
         c7QrvCilibx42fY8UGbwvBRrvzwGcF08ga0aPQdEQDzZO008EqZuu/zqZbuVyQe7
         gOAQPA5PTjw/N5K83J2JPB7ahDxwiRm8GHycOm3mb7s8wq06G/KOPElEiTy8Vk48
         h2tuvMNnVrwz0Wq74LbzO7NgbLsh/Gg8Hf0kPLl/eDwaDHW7Lje4u3iNjDsxeXc8
         9IKbPOTzzDxWOcM8SSzRvPvBW7x6GE68VQZHO/z3STsLx8M8EZRNPAqNqDz1iDG8
         3z0yvHo8SzxSyJ26ltwPPCEwprunMgs7OSTDOiwIrztH+be7AXNKPBo9nTyLGSQ7
         JuqXPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgHXoJPISk/rtgy4c68KmFPeVyxTxWqeq8
         zGMBuwGR1zspGNE6eFduPBUR5Tx8SMY8l10CPXj4/btreF+8l1NBvG6rWLx1xIa8
         qXgVvHr9K7ucRlc9tJ4pvQX3Wzxszoo8WMwQPdGOIz3aX405d8LGPOub5juVyQe7
         K7OWPXr6rDmkJ5Y8/Y+KPN9nlTxhW766QmI7uz+2VDrex1c8unbGPCHYID1M4Lo8
         kH5+vCKScbyuLJg5eIEZPbNgbLscdqw7iARVO3pYiTxeDSa73MAyvGlbkTuy0Ik8
         uFmvPA76CD1H7dA8imixvA3BibweyAw7dIeWPIGjqTuvMaI8LhKVO32+nDzP8hW8
         9leyvIIcMDxORfA7PgyZPHaSfjzXyye8+LE1OxY/pzsTxAa8w79kukvR3zryxQ47
         0sGMOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVkCCO+BMg7rINxq7u1crPO/8kjz8Swe9
         6rA1u/0c57uhcbU70xcBPbJKRDryKwC6+jyfPFetej3SCwu8OdpjvNSBe7zcv4y8
         xv1kvGuolry5REa8WEyNuoGO07uYzfq6pnIcO3Kgsjzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu8l9sDz+Dcw8t/6xPHOxJLzTixQ6Aj5xu9fJczunmFA8xxJEPFKBEjwMBJM8
         TdvqvNgUGD3Rfr68B3DPu7NgbLtNqp48SI3XPIctTjzPyQu8qf1Tu/w5/bimiJS7
         RimMu7Kjzbqx4W475e3Au0aedjwiaLW8nvQFvKd6nbsOXG47aFGvO5pqq7oAi6m7
         dcLDu+uN3zuV6BA74DAZPM3Oc7uqtOI8/cLAOxJR2zn+0U67THTIPBRWwTyLGSQ7
         lgPiPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfSpRvLm2wrsijY08VXmGPGgvFT1Uywe9
         q9o8vAPLTzvc8Bu8jItWPBdEkbtm70w8fS+NPMoRtTzI/o49j3JWvE0De7xCn4y8
         9TlvvGafp7xIb1u8b0OCvEuzljykmQQ9dbIfu9GOIz3b+r+7EqZuu/zqZbuVyQe7
         7T/NuzD+9Dyo48k8GNGkPNK9grs84Hy7K6zxuhlUm7sOHXM8totFPCS/ITzg47Y8
         omJtvO7ZoTxZOqG8OloBvLNgbLvMh5w8VhuwPN39fzxWBgW8973nu3KL/TrLYRG6
         nOKDutMC1jlhVhw8RshAvGXjizw8Q8+8Vb/ju6d6nbtBZzY8Ibh5PJDvIzsWOwK8
         4mBmuxzWjTtQ35k8G4ZCPPhyCryD/JM8daO+u4iKJ7wuXrW7NbrQO1EuITzD2827
         e2SvPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+Ohgu+pNYzxX7EC8df4MvMArILyiwBk8
         oyoivFF9YLz1uwA8bLCquwNTOrvhhNq7C018OyHbH7zUAVC8erPhu1FYCbxW3s27
         y1GJPQx8QDzEBxe8nD4pOqvyfrkODa+7yOvtu0452jrb+r+7EqZuu/zqZbuVyQe7
         fDDEPBS8GrxkfEA8TITWOjZ9RzxUJ0u8fbSCvKLJ6jsjWgO88SgEO/zaP7wxJ2C8
         7mVqPL+WFbwbrCe7T5jDOrNgbLtlimy8gKCIuyOZDzsxSny8Wvrkuz/4dDo0fJS7
         hR9UO/lqSrpqbi85Td1duuI4TzwPBIY7DI++u6d6nbtt1s06NYMUPLp/rTtOF228
         Jr9vvLu5+TvVdBe8ZDaluoqgsboIbi074MNRvCFKybpE2mK74/Nmu+W8CTwtN4O7
         BSCKOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgi6YzvIQA/btmVZA8VXmGPNro9zxiDpG8
         41z9utR2nDgZGUS8NGqzPOCnZTzXHOE8q33ZPCZGgTquHc08v3kbPA+lLLyf5lq8
         doz8upFpU7sT5dQ52LFRvIpfZDsyQyU82bNsPHKgsjzb+r+7EqZuu/zqZbuVyQe7
         ETgbO/UCyjzt8bK6MaeqPB7ahDxmUeG6tGgAvIvR07sfa5Y8Uk3LPEdUzDzZytI8
         sQiQvDRNijvhglO88gJRPAQJEjz0jKA8huHeO4obpDzJe7K5n33du/vfATszTWk8
         pdJzPPC5QzzJQaQ8sWiFvEp9HDxUMmO8LY1/O6P6YboxgbA8aPdfPNmOdjxlqtq7
         YhMtvOuwubpquoA8Qf3SPMcNgjy4iac8BYILPLAEs7rk8ZG7zTXpPIfN3DzApTM8
         GPeSPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgbdUCOx5PJ7wfdhU8df4MvMArILyiwBk8
         P2+AvNrI4TsmTs67I+43vOgOQbwW0f67hs2MvDWSgjw/RLw8hhg2vGZwR7yGXWC8
         7Y48vOM9FjomO286yDNhPNI2O7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxS2Bw8eVF2vN9nlTy9vTK81gO/O8WFBLyecVI7qw3+OwIhoDws8qY8
         cK3avNfrKD3jvN+7rjLuu7NgbLvMhbw8zx21PDswLDzaVGG8XLH3uvGT4rireh87
         YdSsO4C4BTyGWTY8DLKDvNrzoDywOCs7eVf2u6d6nbu/NHI8uaNnPKir9jsq2E+8
         rvP9u1Y0KDs2kfe6Czu0Ow/8D7wwSy07aXNpuznIoDvLvtq7vWlZPITEjzyOhdi7
         FlDjOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgD2TAOpFmB7x2E/Y7df4MvMArILyiwBk8
         VgERvN9MpjvHwVe78lD+O//52btfLn08AvhgO0RlbbxwppG8fuA9vCvyGT3N7DM9
         epxHvBOtlbz9rVi8eXu6urjWqrsODa+72bNsPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         ykf/uhS8Grw908w8Fp8FPKH1pTz3nBK8i+aYO4Qz0rsuCE678wQBvPzaP7wxJ2C8
         7mVqPPkCK7yB9eA74RwgvLNgbLtlimy8nSPRuwgG97t6iCu8fBp6O9pmCbzcT2W8
         eAWjvFJ0fLx8gpS8WHGkPJiuDrylm9W7uSZIvKd6nbtqs6W8JARLvBJyprxjp4C8
         OVoZPGxw8rtcozK7Fh6Nuz4OG7x1KIE8LJVEu+M7lrmlchm8M5CDvKM41LyQPSy8
         8kLzvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqCXFu1InFLzd9nE8df4MvMArILyiwBk8
         ImvTu978bDuPliC8tqIvvKwdObxE20m8R9ubvPP7prtY7v48sq2KO8f0ELwBlKC7
         zmpmOj4HPDsrt9e7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzpHWO8GMKUvIIdpbzyB+27icyDO5g8K7x5uoS808fSvPzaP7wxJ2C8
         7mVqPB1ghLq1EeG7NH4vvLNgbLtlimy8GCK2vC1c5bz1oyW8gjWSO1adH7xhn6C8
         MSDNvFJ0fLx8gpS8WHGkPEenBTwfM2O8HmAtvKd6nbtqs6W8BW+ivF6m2LyOHwO8
         /XtfO7mq2bs/p4S8T3XUvISpK7z98ZC8YzIFvHV5jjvkKju8aSWCvMBN07yQPSy8
         LVG9vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAghjykvJOdTryHzfo89UwEPOqDczz0DAm9
         guTPPFg7HTyVb069JF+vPEHSGzw9fhY9NOKMPPrbcrwBX5+8ZPdQvEulbbw9L3S8
         5m8XPvkscLwHQlS8WeTJOwl/ErzhOee7vqYrvCIgwzzb+r+7EqZuu/zqZbuVyQe7
         dfsJvFiFtDxbXdA8s/GnPP8BhLwrPX0867DMO2uUH728SGQ8Km9jOl+lNztVcy48
         gVd1vJ2QWryRdzq8UT0lvLNgbLtO9x88dEfpOyDjijm/uR481bTaOweLFL2Qkcm7
         6CFYvOTvB7xMDNK7jGBcO/LCS7yOade7mBNRvKd6nbsp/HS7zuY6vAjtdry3aVa8
         2eo3urnUmLrOKU47nULsOg/8D7ySwaQ8oOD7PKKqTTzeGWi9/4yDvPJcsLyQPSy8
         9g3kvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgBJguvA3XEDyermq5df4MvMArILyiwBk8
         0jkrvFnAELz+Obw4SFHFOhmeizvf9Vk7Mqw1O/uzAD3ClZ06JIstvFatebzfT128
         nIlDvMJPRLw5+Lc7m3RIO7jWqrsODa+7LeqCO+ltj7vb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8Grw6j7Q8c7LXO9n0xLuUqze80vNtu6ylfbutoBC8hUERvPzaP7wxJ2C8
         7mVqPAWNnDzuP4a8w10qvLNgbLtlimy8JZ3xO+2PBrwiY3i8s65muuAMhLvXZoe8
         ZK2XvIn5T7zdFWu80kBbPKsNBDxKRIq8VpsvvKd6nbuHV268RGmPu08MhrwYfj+8
         j2youzYkW7mZ14K79mhbupTB/rvyK4c8KasdvHljObsoJo+7JXz2u6Fv27vFGnG7
         IgnVOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgebkTvGlDCjvwjrQ7QxToPOXMIT2ReQa9
         LN4FvKYa/rvvRui6AE0DuortSjzPJfk7GWB0O4ZQUbwfy789VUmgPNzEbrx19368
         hSVcvOM9hbzClD+8WEyNuo7nmjvhOee7XX4QPOltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvF6QmzwgpMM8XhHqO0kehjtLCyC8yT/gu7fE4bpn1By8tlwsvPHJmDvJiBY8
         Ca5xvKSi37vkpoC8jbsQvLNgbLsuk5k8bNODPA0V5LvuL168aTg+ui3RmrtXT4+8
         MKOjvJwcFbyC4Rq89i/sOzrYiDsnOaK8ZJQ2vKd6nbs3ZQq84Qynu7bqj7zTGYC8
         Z3MCvKLxhjs4LRi8mC8VvPhyCrxQSo48FrXyu6g+TjvUlDC8c2ljvE23sbyQPSy8
         cTEgvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg3z3Lu5Z5FbxW/HU8df4MvMArILyiwBk8
         RzFWu+/mVDtyFTW8MLQtvCaLS7w31j28IKeYvOLFfjpYc3U80pYovFnkGbyBB8s7
         x+L5u7/ZiDwKdwC85I1bPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         8IiGuxS8Gry1mk28oQCtvMCPlLzuoay7McmEOx6jOLyDqUm8ijSTvPzaP7wxJ2C8
         7mVqPJDLkzuNViy8HJsLvLNgbLtlimy8aB4Fu0nMf7zgQ0S84VneOtdj47tb0m68
         mUN+vFJ0fLx8gpS8WHGkPPHdxzkYD0C8PtsivKd6nbtqs6W8BavFO2yGUrw6sN27
         /dNUOxL3x7tF1IK8mei+vISpK7w3Yl68JjoOvNP6pznIZhO8vbH2OXqnUzv3McO7
         EFPaPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2lLaOki3B7xTLPE7ppn7POqRCD35X/y8
         r17/O8WtLzvpvEO73457PIEfVrrFijA7qFLiPNUQcTyYRYy8hag0vL5DWbw/loK8
         BcbDu9+1lbxh0RM9GLL7vGdXgjwUKPs8IqADPahEHzzXptE7EqZuu/zqZbuVyQe7
         +ovnPLMwZDxvb608/aquPN9nlTx/o7c5/qaEu4AagDvXFGc8nq/hPOiT+zwfwN48
         H/mAvDxAM7tHpj87HlaePLNgbLsMwJI8HCW2umsuqjyZLfI6eAyOu+rQ87kgEaw8
         gJqgPOgmvDylwp48sshtvADOpLvzLVI66RNgPKF+wbnM3Jw8mwIrPJv2iTwaa5U7
         yW9RuxC4RTpQebI8kke2PJNw8zsC5Qk8uFdWO6FCrbnJX0W72vG1u6pwvLrGipi7
         YGGEOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6J2jOqU8ErxhoQk8S5ouPeqRCD2xG+y7
         bN6YO3tnkDtAdKK7AkgoPScphrlAAxM81owGPdXx8jyveZy8eqYqvF1zVjrIt028
         1PM1vFeXobzZITM8BbDLvPAegrsqplM78ZdzPbgGt7lZBss8EqZuu/zqZbuVyQe7
         dfsJvFAjCzyV+Gg84pQCPaH1pTz0aR48O8bEOA8fjzvzheQ8YkiwPOlHyTy63L48
         4BhCvMWbAjxCOSU8ueqRu7NgbLvJTh48ZrLqPIavxDzrN424e3JuvCnISDxecbM8
         zdW0PFTZhjyTeJw86tiCvMFsAjsNWm07+yxoO5rNFLsjM6U8ZOeKPBKMtzy3Cbi7
         1jVYvJ5b8TsZ45Q86UG/PHjKBDzpC/c7vDgLPDWIqLyTQuQ84eeWOsUYIzvzgvi7
         UpsEPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZwIyO8CgE7xQ3+w7L8zKPOo3rDzyQZu8
         CnY2PPE2jjsTjUe7NriuPLdkSLtvcRM8Gne2PPTmSLzs1KS8St5RvPx+YT3qhC88
         RxsFvOGZYry2Qni709wevO7aJrxbsw+8L+sGPZGK/DvaX405EqZuu/zqZbuVyQe7
         7T/NuyagJzw/xsE7NW+yPKH1pTw/jhI8BSfdOobRarrOKYA8eXmLPF9pkjy/9aI8
         E5ZnvGgDALtPYEE8myucu7NgbLsNN2o8ml97PFOMhzx2DdS5vdhAvMF2BDzPg548
         rNWxPD14tTwLAqo8bCqGvBggQLuMHGY7rTr0O5rNFLsnEpw8DiyNPJitqDwE83i6
         lwPiuykqiDsa9OQ82tH1PGAlPDzEiBw87BptO6t72Lrqkg84Kzq+u7JQ4bvTQAS8
         rCmlPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6yhlO1BaFrzRrNw7klHePOo3rDy0A828
         TJIkvKiU2zv+fpy7pMcEPTvcPDvlfBg8egvrPHHCY7uzx5+84Lvuu298MLwKCIy8
         zXBnvBNFl7wHdHI9Y1vju0pG/Lt0wG27bVtSPIIf5DzZO008EqZuu/zqZbuVyQe7
         7T/Nu4kiEjzI26k8VZK7PGKDtjyF0/e7zHsDPF6qbLv71wY9Vfq+PANdjzyZ7qo8
         Y0D7vPH+ArwjVpS8Ji/Fu7NgbLuu5tU8lHirPNI7uDywAa27omDaOubc8LoTTIc8
         VdZAPNFlNzwI7OY7h2FIvFsVELzHbfW7HLjiutJKhTtddlE8+KOVPAF9STw0e3e8
         htakO500nbrwIiA8B4UlPAiL3buw7cI8SXlFOo1CADzDdmC7hpClPDpFGjwsQAy8
         fHGKPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAggNN2uAQWHLyQfSY8u1crPOVyxTyZ9gi9
         vzKxO3JynDuk3PC7t84OPCEBT7yZruy7KPRZPPnFfrxnRpm8AykyvK4Q1j0FtUG8
         qTJZvF+mn7w4C1u83mwKu+7aJrwODa+72bNsPKhEHzzb+r+7EqZuu/zqZbuVyQe7
         dfsJvIfn6DzXItA8+ZqDPCURxzxkWF88N9mKO2e3VruEjIw6WGDiO0v53DoCTFo8
         oI3zvAMAnry+/3m7jbsQvLNgbLue7QI9LeMQPdhAKzwCJnE8ev32O5GLLbt1FAw8
         kDtlO2zXGDssqS88IkIWvH+1orm4sq477lspvKd6nbsA0Xc8+CxhO1ydjztUAIo8
         Bj8BO6q9RDtShk68a3UEvD4OG7z1FZa6jVCYOz9epDvxKQi80jk1PE7KazzePhy8
         LMwWPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQ9OiO/1xF7xHh7U7df4MvMArILyiwBk8
         4mzMPML2rTvNorE6r8UtvIgMQ7wLUSy8hIBDvCgr07seJU07uiLjO+siZ7tCpc86
         UQENPGNX2ztbN7u7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryD1Va8RlTmuyURxzxMg4472JzSO9ybLLt6WQQ9y529PBpGqTwCTFo8
         HaZkvJuWBryCgnO8EkkUu7NgbLtM+bE78pCHOxWRvzxzdWq77043O1ZZy7qwAbg8
         XHGJPD9ilzzfCT08eBiOvMNaLbzf8s27//bwOqfgGTzVFq48M2qVPOucgzxeIS28
         vBO7Oy2Bebq0SPo8i9b6PAAZBbtSwrA86FhPPL0G2Ttnogq7YdfOPPWkWjzFGnG7
         B996Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6hcCPWY4RrwQ3my8df4MvMArILyiwBk8
         HsUEOzrQ0jzKpZI8Iu+Iu/XRlzx9sB48540ZPA5qALswFMi5nQzPOyMlbTvbY2m6
         uAvrOqA3vrohHU676CY5vQdqQD2cWUE8vqYrvFXeGrvXptE7d8LGPDyXij6VyQe7
         m4ghPhS8GrytP7S8HGqpu7IdWDjqUO46he/vPBkRrjyw6mO704c9PKBGG7w9WSi8
         /1nlOyUG37v3B6m7/OEVPrNgbLtaSRO8COa/vP9NMLsFaYM8BnXPPO9oI7xsJUc6
         L9vZO1tBDbxHqcW7PGd8O4uzFrwzgRg7zyO/PaP6YbpmFTy79bGQvIUaqrtFEEg8
         aH2aPOjLJrzAI2c8M2I6PELkvD0OvM27ednDOnZ4/TzF4Zk8biDcu1Xu2TvTMAA+
         1Z3HvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgTJwLPVXwTryeKoK8df4MvMArILyiwBk8
         CTQ3OwM/5jxFgqM80AMRvM+MJbsTlr27idUyvO6TproDt/I71BMjO8ZELLt4q5m7
         V70DO9XtljmcwE05kJi+O07OMrvhOee7vqYrvLS1CbzaX405d8LGPARqHj1212g9
         ETgbOxS8Grx6SYa8UzVavEkehjv1Bq071unuPLHzhzwcvEE8yocpPDYmNrvmljs7
         KtPluz3axjuxalW8NrBnPRuVrzzLMrE7/g22uyGcRzsvcBM8veC9PBBpvDvewnc8
         aH+RPHr64LpCqaA6XzOXu9MgorsVwEq7Fc/IPaP6Ybrq5XI7bSU7u/Cy6TsKIeA7
         1U3BPH83zTvRhiM8sjV2PCpbtz2xpgi6BzJzO9+aAD1E/448RzvjO5iDqTsB3yw9
         aGg3uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgE1OOPNSURrzdiQe7Ht0+POo3rDyHUx68
         49c+PMUhxjwfyDI8DfsoPX6/ODwJfPc8TNDOPMlsBz2JiYy82MJDvJOHxruVdC27
         4U2Fu7aam7zKSeq5Y1vju4pfZDu9LNo7AAM4PCUacTvb+r+7EqZuu/zqZbuVyQe7
         ykf/uhcbvDxvFek6L8jXPCtGBTwwgXw8i1LNPAlgGjxzSoE81pvIO1+lNztaZ807
         SjeZu9RSVzxDFQu8B3DPu7NgbLs6TgM8CgIMPG827jsqCWU7iDuEPGNzYDx4w1E8
         eEOKPDZQrzipqw25E2zFOt+bkbpinBO8PWyOPVN5kTrDXMM6KY4yu6o1EDxsR2s8
         jharPGaVDDt0/EY8UyG3O3OqXbsakQ48JcsCO3+G4Twm7FQ8bGm/O9Zo8zmBPcg6
         7VQuPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7R8xuzUlGLyyiUc8u1crPOVyxTyIMIS8
         jvwuuk2kuTufYvC7bNVfPUOyVDxK2wY98bvqPMB70zzxbSu8/gygu3ZxKDynxYS8
         FwVjvAsIqbwYeao7mygqvIpfZDsGmcY6bVtSPKhEHzzaX405EqZuu/zqZbuVyQe7
         fZdXPIfn6DwHVI87CNLtPLBhJjzfXpE7pBlBvG3UFDsY0RA90j3ePMXCYTyU1cY8
         iy/4vI1GLDm5cpO7GzXfO7NgbLv7OhQ9SpeMPBt83jwgkZ67/MavvFMqNDxhN/88
         /jbUPJA4mTxMGow8AP1vvMPLJzr4RlW8RAILPKP6YbrG7og8OCe4O1xc1jxXxTm8
         /O3yvGfjajxzDzU7iZYSPAAZBbuwVVK6fCXwOu3at7s1Wbk7omcbPfKU/zym+jg8
         tcXQOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZLYBPaAfP7wCF3O8df4MvMArILyiwBk8
         JUf8Oo+xyjx9S5c86X8muyfLrTxhSmc7ZkGEPOcCNLw1w9i7evquukcrlzwZ22Y8
         1SKEOyVCGby0fJ+76CY5vUyEDT0GcF082bNsPLgGt7kQt6M9CCLdPbf9+z2VyQe7
         uf7YPRS8Grw277S6gAgvt99nlTyMHKM6n9rzPNBdrTw9RIK7a3ujPPzaP7wxJ2C8
         7mVqPH2ndLxcdak835kUPrNgbLtlimy8QhP1ug+0JLu6SCm6NqoEPYjMxTwo6qo7
         QyLvPJaIw7tlHzG6cR2LuZtwqLzs1ck8dKksPqd6nbtLPAw6QKcVPCGziDs1hN+6
         QqDhPNempjwgaUk7vsrHPIlpHT6v8Lc7tfJPO4AW2jx/D4M8O+7sO+7uxDywY+c9
         F+QiPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAguhLEu9FYD7y5Zmw8df4MvMArILyiwBk8
         MgRIumcwsDpOvzG89tw5vP+2RbyQKTK86rW4vJv1DDsxBEw8kTYjvEZrhbo75hE7
         DEsavDkLlzzjLy+8rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grxl5qu8KEKhvN9nlTw2Fk+79vmLO6QKNbzQqf47fAqHO3ozrDq2XXs7
         Ov7eOjz9VTvQK0G82KmHu7NgbLtZUuw6auyQu0sdFDtiPq+7/ASeu+/maDofen88
         n2QqPDi5JDwfF248QLCVvCWrgDo1dYU8QTtau5CSKbsEBbI8DC8sPN4rYjwuW9S7
         EA4qu961YbuxmwM8fYgtPBWGR7slZ8S7bej0O4yTiDu4h+e7+maRPEAAMDzzgvi7
         aXaUPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6BAQOsCKFrzyCRg8u1crPO/8kjypgQa9
         d3lMvJ0oyzv5QMq77pnyO1tSFbxi+bu7j0ygOw0IRzu5/o68WExivKpKcrwbmIa8
         nslevO8EULwc3lk9b2mRO+7aJrzEySu8c/PRO1XeGrvb+r+7EqZuu/zqZbuVyQe7
         dfsJvMl9sDwgEso8UxYbPN9nlTyRRD28OUnrO2tj9rvU62273FMFvNyREbtm2bc6
         eP5WvHZmXzuZTJa8w10qvLNgbLtnqi48+b8uPGBFhLtEwFm7tru+OyXkebuQWG48
         Ml3jO+MHvDuWSIQ83cfQvD0Q0Dh8oCc8tbMrvKd6nbsdV/Q8WlmsPMgcODzr9Fq8
         234GPGmihbunB3i7lbs7uieFFbzPBdg8RtTpu0ulzjvuwuS7uvhvPFm8ermq6Ca8
         lqApPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgx9pOvIpjQbwPhb88df4MvMArILyiwBk8
         7OgRPe0v0zs4Byy9iFMxvL63Nbyyhh68SPFLvHg6GLyoolC7kt17uoZ/1TwH8e27
         5meMOihfMTwJQuO7yDNhPNI2O7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzCtZM8IXATvEkehjvKNtg8SClpPGUb3rzb+lY7M5kQuzYmNrvmljs7
         giv6u2rcOLzdNEO8NH4vvLNgbLtcDm88ZdrlO6Ot57rVa6E8Co+nPKqBoLx+PDG8
         Wmd4vDNjCbyQr/m7Qry5O1fNz7s7zVu8lY41vKd6nbtTcLi7UV2vvP5/nryB6+c8
         4nsJPDZkKb0O/YW8PJCgvISpK7z1tQC9F/RYOzL29zwjJ2481ttgujAZDbyQPSy8
         Xf61Og==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgHHMCPSL9SbypF2q8Go4tu1KwJjt8AQi9
         21w2O5gC1zwySJY8WgoIvK4UE7uSHzS8EGQAvAbfKbyRPaq6paCsuxE7CLxVCZQ8
         7ZsRPVLR6LtjGQu8b1A/PNI2O7zEySu8vqYrvLgGt7nb+r+7EqZuu/zqZbuVyQe7
         dfsJvIzWDT0zo6k8q1T0OB7ahDy/raW7an4WPPvWWTxtlqQ6wvgcPJV4TzxKQWY8
         MU7cvESFMzzvfBU7TEAyPLNgbLsNAq08CYNFPHuaKDwdP4u62fKXvPOapDzq1Hs8
         346ePNUo5DwO5cs8gVHUvPgnULotiao8wb9lPPpWdDxNjs08SBwUPJGamDx53Lm7
         i4k9vfFWyzynZFQ8CMrhPMVj3Tx0fjq7cIxnOiM3jDwl1o07BDEOPDd+NDz0+yg8
         X/BFPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgL5iWPHllMLzrSo+7u1crPGgvFT39BQa9
         7FQtPM66oTwqaVY82LWhPKWVRDz8PSU8qHpHPCWCabzlaY285UlGvLXgsjxc5GA9
         oXc/vBVRibwCgUi8sizcOu7aJrxbsw+8AAM4PLgGt7nb+r+7EqZuu/zqZbuVyQe7
         dfsJvIHdLD3k9sY8F1B6PGKDtjwK+eE7b3ahPPNHKDwZzjc8uq2JO8KPyTu63L48
         G7XwvHUogrxBU5U9B3DPu7NgbLsMH/U80c+OPICjnDsVwRk7FV4DPdQrqDwkDXm7
         E43Ru7dfLrvUv6c7KlQLvLLUYLwhOkw9iSiUPKd6nbu7ed07d2Ntu7uUL7wn4ze5
         l1H8PLiztTx+1oK8RY6MvGav87tDJ8q8WCsBPPB+ljtlyvG7uF+nPK/2hDwsQAy8
         wcsWPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCIaJO+akMzylw3m8df4MvMArILyiwBk8
         aXslvP4EKbwAsAE86cw2vLojMrw2rUi8zQKvvL/7V7sPQAQ9TQTJOcvAKLu2W727
         X6I8u2JlHTs7zQ28rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Gryi+C68gWrKvHOxJLzQSk+8MEsivCae9TszIHO8By6rvPzaP7wxJ2C8
         7mVqPDi1O7w5tkk7NH4vvLNgbLtlimy8YHlXu2YkqbyLJw+8CEgavHhS4DtugOq7
         AJKRvGvNDryuN/a7OumLO/4ghLs7n+K71oVRvKd6nbv9b7S7J+gCvLWbc7zGpFe8
         f10zvAFMHTytXnG8/njDvISpK7xTyEK8t9hbO2e2Jbt+/Ts7W3BvPFSdxTo3PiS8
         +1hBPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgWzqmukafBLz5nR48df4MvMArILyiwBk8
         GRjruzXShTstyaC76GsdPNiDxrtDuhk8AppIPIvWmjughpK8zr46vJcwd7xoilq8
         gnydPbL7A7zB8Ui7vFdXvI7nmjvILAk8kN6dPJGK/Dsj0pg8d8LGPPzqZbuVyQe7
         8IiGuxS8GrzleeW39SByPLIdWDhPMb+7qag+O+LxB7w3Bra5iSEau/zaP7wxJ2C8
         7mVqPLjnAj17iYS8HJsLvLNgbLtlimy8ChJlO4XarDia6+m7MebxOj6i/7txohC8
         Pz5AvFJ0fLx8gpS8WHGkPE62xDwhD7O89ZQyvKd6nbtqs6W8NxaZu3lgPrz49AC8
         Zfx5O2uFqbuskxw85xsVPOLpBLwW1AE9rLwNu4WHmzgOcRa8mWpzvIH/sbzEkyG8
         4yO7vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQ9Ffu8U+oLsmIQU8L8zKPGgvFT120gO9
         gsHtuwyKhDn2x5u7rJNQPEWwO7uE7TS7taVzPBRYQ7yfH2+8GLwovGdcU7w9GE28
         RhWmPduGzDyVwiu8LMBAvCE9tTy9LNo7mUKdOwdEQDzb+r+7EqZuu/zqZbuVyQe7
         BlOUOyBnpDz7Vqg8isaLPLBhJjyHMc27q5VMu6Ttpbr3E1W7of1BOTmxkjt2PP07
         LhlUvMVgCLz+jDA7dCJjOrNgbLseRpI86vc7PESnDDsbDhW8+n1su8RuPzunCWk6
         9br2Oyi3lTupWYE7NgVJu5j3yTsYmV+8PFkgO6d6nbtckxo7cXstPKJoEDzn9pu7
         IBN7vInsozwG8N062jhHPAMBJjxejEK7YOFsu89HDDsLdSO8CBFru875orn64I27
         6oViPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAguAWcu71JgzoHhkY7Je1yPeo3rDz5GnG7
         p7+FPBFu17z4UkY80o4VPeB2iz1BeFc9ORIFPTrVWbyVOiG8dwi5u8U8uTt2G7c8
         hwW+PBZ2d7yc5iG7TY4KvepScDycWUE8M2PFPJCNZT1+0TA9OvyjPTGcST2VyQe7
         /PJ6POyIZznlMuI7MU3qPLeYaDz4gG48luSLvOD7nDvHMa48laijPMWlBD2/9aI8
         DAggvAXDMry3k8E6F54YPLNgbLvqgyE8MLR+OxOEiTzbDYI8Rm4IvDSc4ro9wWY8
         HoqSPPrizjwieno8lRAFvDLOaLxNBX48XjRNPPpWdDzMme076dHaO4HUdzz2GNY8
         jSK+OzU3ibz3qu24KFoBOjed6LuS3D48KMegO0tWX7w6KwQ8TuSwPPUvCD0YydE8
         2EQbvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgMGenO30jGbw5MLU7df4MvMArILyiwBk8
         M9rCPLCPvDtcRZA6TSkpvOZ6OrxZejm8pxtUvC/PIrw8KOy6QZtbPCWoYDvJYgU8
         IpGQO7YPnzsEeh68yDNhPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GryG14K7Ar/UuyURxzxzC2w8caiDO6igA7u7S8U7AViZO0v53DqeQ/U7
         uePxvLOzjrzllTO8jbsQvLNgbLtvhsA8lmHKPHhKBjy3T6a6cZ6FOw22ULtph448
         7nRvPNchozyfwKQ8/uW8vK6GqDvbH6y816kAuad6nbuPuaI843vCPOaOgTy2PmK7
         vKTVOmT0gLtR9P87qKhUPM9Xhboi37g8WW/APGf93DuqS2O5307Du78Bm7ssQAy8
         gYP4Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgNgr8u2/9zrvDJ1o8LK4CPeqRCD1Ltvy8
         KOfQOc+s9bq6uQG8LZQtPcQB+jw8xxM94/AkPaV6Qz140Hg7+1kkvP1webx8fom8
         8MtZvG21qbwUPsK79lM2vUuzljwL8LQ8d/RVPWfNbT3XptE7d8LGPPzqZbuVyQe7
         fZdXPIDtWDx8GLU8KEICPTZ9RzzOoaS7Cb77u+ACg7ta59k8C7ncPAmqWzwMBJM8
         zIP6vMB/+jxRt4y8/nXpO7NgbLuyCM88wlOgPJXOyjxQnuS6CxkBvIX9bbuP5uU8
         Uc+/PHseZDwE2mw8zY+ZvNJKDjxquqq744ULO3xqEzxU2q88uLZtPCTVwTyRInE7
         Od6nu0epHLy+Bw49KLyrPHOqXbvMu2s8+0C3uxs4ybtRWDi7Ek7QPDuT/jwko1M8
         wbR3OQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAghTObu/qp+ruGt0c8df4MvMArILyiwBk8
         aeO0ul6avLlNgwO8pfkvvPxURbyRoj68im6RvBkKobuLzkI8kpQ3OvgW/7rix4E7
         yhpkO8CZmzvowQe8yDNhPNI2O7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzRn3i89PyYvN9nlTzUJQE5WIE3usPm3LuMwjU7wQ6Su0bSkLoOWd07
         Y/SWvHtHVLyEXE+8is0nvLNgbLv8RZo8qMm7O8TuXbsfn108NdIbu4QdaDsQIdW7
         ZxtSvJNG/rtlvcq7LDrLurZfGbxDY4S8mIBMvKd6nbty0yu79qSMvPn+YrwujYi7
         msyuug6Yirso1HC8ExKkvISpK7wifau8i7ygO+KsKboH0K67qh9gPGBTibrePhy8
         agSqOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgTrOPu8WmGryK5GE8u1crPNro9zzQggS9
         0IIru3tnkDvHlyW8ThVHPJ40obv+nCi6NaV+PGhlcbwNCZO8UAQGvHLmlj2EAzI8
         jaxZvDnFmbwQclO8it43uHi9wrqYzfq6pnIcO0452jrb+r+7EqZuu/zqZbuVyQe7
         YaFcOaKoED3TTMU8P9hDPKH1pTx4Gw67gs0hOzS+xLssqf87dGhGPPX8MDyNvOI8
         DPDtvCJ2FLgIhqA8X85Ru7NgbLvb0gU93iH4PFJ6JjxW3wW8LnwitW/dg7iVYi48
         WOxwPPPtKTwFMFk8m4KAvH7DVTwLdv07peQ0OhmQazqjwaU8OYCFPG2yczyT+jG8
         U4y5O9BZLLtIE/i69Fm1O89XhbrD5Ug87Rc2O2PCvzoHiqG7Dea/u2jE07oriLi7
         xKODPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgyUqQurprHLzjhDU8gWJSPN+t3jwrJaG8
         ebFUvFCY3zs22ua7c04qPKXnIrzuKIQ7BTo6PM8Z0jx/Vzm7Pt1nvE6DFbx+mDq8
         wNVdvF1XT7zzuTs8it43uEpG/LsODa+72bNsPKhs0bvb+r+7EqZuu/zqZbuVyQe7
         dfsJvJKA3zxN7QU8zyNdPKH1pTy4Lbq7R9d4OxSyELxfno88XxR5PIx3tTynKC09
         tB4Ivd7xBz0cevW7D4vWurNgbLuIHjs9bMudPKoKkjy4++e7qDcru6/LDDkOQJk8
         +dGvPEg91DxZgxM9UjELvZBIkDx1ByK8TrNcO8yBNzvInRw9rnWXPE+ftjxcrxC8
         qE4hOWSdqrt/44g8gWR7PM9XhbpKagI94wxMu+MxtztEhIm7eKHLPKwYljwriLi7
         0BPbPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQBqpO8DKBbwgqYo7u1crPN+t3jwgUAa9
         WJQmvE8b1jszpXi7rLsEPQJ9sbqNwps7CY2mPBpvDTy93J28XGtpvCV5fLwDqIq8
         d6JwvMcwlLyMQ1g9tMCdOe7aJrxbsw+8o4dfPE452jrb+r+7EqZuu/zqZbuVyQe7
         dfsJvDOOAj0NPMs8vIuzPCURxzz7IAa7wDKWO3UfJ7rrq9o7TJDUuzYmNrtnmZU7
         6EXxu29y1TsWplC8is0nvLNgbLuSI/Q7qfnhOpopw7u1B5q70z/vO0m6+TlNX4Y6
         SAEHvG1u37pLIFQ7HMDNuyagvTtJULC8YNhOvKd6nbvqBro7vy8tPMGSkLu19oG7
         f4abOxjnMDvB3iA8EzCsOYSpK7yeWzE8W8U7u+tiojshXR27LpbCO/FZuLvePhy8
         briDOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg468qvFF6DrzG9ZQ8KcpyOv+XDjxA0Ae9
         ihWOPCCxUbvktKO8PGH1O5OFdbsaN+q6TxCUPOhKRT3u0Fq8FUxsvKTLfLyN3Yq8
         7shevKpzf7z83mk7CnjBu1afwzsGmcY6Bpu3O8Mgojzb+r+7EqZuu/zqZbuVyQe7
         dfsJvDOOAj0h18k8ngmvPNn0xLsIFs884friOiIKmbzgb0s8trF0PMKPyTu/9aI8
         h3IUvfoLjzx8qK+8q3oGvLNgbLvlEgk9V0wGPbmRiTzZ1r08/oMEOjPrYryIkn08
         wOorPOlMurr4wsE7ma54vM5E1LsiqCq85XGQu6d6nbvMJHg8VwaRPPkzZDzgtdY8
         ELOAOwBfOLwtSLY847pJPDed6Ltro6E8j0W4PIQ9Brv1qVm8u/JfPLNQozyLGSQ7
         mx3CPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgR+sxvCa8x7uodIE8VXmGPN+t3jyT0wK9
         hI8mPB4aDbwjDUW8mROyPIpSmjwR/LY83Ni2PI8HPrw0cs88r5F1PckuFLyPeoG8
         U1lNvAl1gbxN81K5DQiWvC8PqzxL0lC5PhyKPHKgsjzaX405EqZuu/zqZbuVyQe7
         /zs0PFiFtDzfL548qqO8PB7ahDxM9/U6hDwYvBorGrzpB4E85ZyzPNnnajzg47Y8
         PbLfvIOXGbyynJi8TEAyPLNgbLvUS948EAqiPGJEqTymXd+72ultvLmBxDv4YyA8
         nEJ/PD5j/jvUYS88qgU/vHCJhbw+l2Q8bzMFO9Jl8jpa3U08W+RVPOTEiDyV5Ty8
         SLNvvB5ixTu/Puw55aFOPPzt3DpZumG5Hdw5PI73DbwfQQq78PdjPMJcvjw63mU6
         STOFPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgv6dNvGwCJryRebA8u1crPOo3rDzJyAe9
         GhHquxGBrDul2Ge8acuKPOAV8LtOk2M8M2klPBbPTbzQKpq88YZmvCRpbrz3nXy8
         pTFVvN4+LbyOKY09VrjLufAegruYzfq6mUKdO6hEHzzb+r+7EqZuu/zqZbuVyQe7
         dfsJvKiyzDyQU8o8PepzPKH1pTx7gxq7i5L6OvrVMbzhLCE8blAHPDMfgDwG6648
         zMervArnVrw9uhI8fmymu7NgbLs+G3Y8zi4dPG4nETxezj67AfwDvJTpKbvZUDQ8
         xhx3PJ9QYTxsn8A8Xo7svO7YhbwD7zY8N8yzuqd6nbsRru08S+q2PPfdiDz5exW8
         vsWdO07XPLw099q6zAuduoSpK7z/xeE8//WgOcWmyzkB1A67WCoKPC+pRjxlSuK6
         qyMXPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgrLTFu/6EErxVeHA8df4MvMArILyiwBk8
         5um3u9wCWjuS0yC8QNA6vHowRLze9jm8mDOpvIfOHjlrYHI8t6q+u8DU17vnMuu6
         gKyMu5H0TjyDdIu7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Gry2CYy8/TjNvOd+DL1U8eG7+36KO3AyKLznx4S8+crMvPzaP7wxJ2C8
         7mVqPJrwprq/v1O7NH4vvLNgbLtlimy8Hqq3vCIJ6rywz0S8/YzaO2o1MbwMIJq8
         B0jHvFJ0fLx8gpS8WHGkPEeZnLtwD0k8dH1JvKd6nbtqs6W8OzbVvE1m07y7RQS8
         Qg9hOzBV0LsGEIi8cwbNvISpK7xFQuO88x/su3CnjzukgDq8BTODvGf8zryQPSy8
         Y1CavA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg1xp+vES3hTwT4oK7df4MvMArILyiwBk8
         OBKXvDdJojtF7qK7389EvECZUrxdP1u8asizvKl/zbvjye26lLimOhGe9zp+Uw08
         iJ0du0lyQjyqsNi7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grz4Usm7oHu0vAY4BL3mE1i8nj9hO362P7y6v2M8q2uuuzYmNrvmljs7
         Djb1u3vQTLzJfUo9NH4vvLNgbLvLMrE7ksJpPLx5+rqoloq8MmdLOxdiLrywRPa5
         w4JXvD1/DbzrIbu7Hg2tOj0pb7yQxDA9nd1TvKd6nbt3iCa7aufUO7/MB7x7zg67
         9N0+O8eNrbxGj6M9yj0EPYSpK7zVJio9kCSivG6aEjsmTpq7I95pvOfnobyQPSy8
         xXF7uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgPTZVu4PwLLyjXGU8df4MvMArILyiwBk8
         dBfTu9DZ2juPliC8HVqauzxvibvrZtW7hJX5ujm3QbzLOSq8BaDPu1nCBLwWVV49
         tzn7u6jCArwji+u7ITDVO+7aJrwODa+7yENMOrS1CbzaX405EqZuu/zqZbuVyQe7
         dfsJvBS8GrxxtiI8EkVSOUri97xyBiS8EeAAPGh5VbxjgiW8uztQvPzaP7wxJ2C8
         7mVqPEcxQLzUmMY8w10qvLNgbLtlimy8L6OFO2ciObzkazC8Q1TLOw2bMLyRG5S8
         o6S+vFJ0fLx8gpS8WHGkPHeMJ7wvHP47IaFIvKd6nbtqs6W8wkinvG03z7wWf/u7
         L2teO3+s1buvuYq8r1DRvISpK7xKKuq8fnFwvGHtMzx3mXa8VApBuweQbLksQAy8
         ph+dPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZVOwvPeBJ7yWcPA8u1crPOXMIT3wzwi9
         zvSFO2eDlTtmhOO8Lz11PXTuqzub8m497rvJPJtkFz1moKS8ABhuvGgcgLxGEIq8
         CIFsvOYOkLwVf7E8t4IkvHi9wrp0wG27FFUAPeltj7vb+r+7EqZuu/zqZbuVyQe7
         7T/Nu/D3Oj3SrtA8gDDWPHOxJLwWr8w78DRdOxEG77ytN6c8+QpUOjYmNrtaZ807
         VK71u/Q2HDzFwXi8/tsVvLNgbLstihs8Lw7KOxDtuDmDC/k7nmSKOz+L+LxEMjW7
         M1QPvF/3MryKSR68T7sFPDhR5LkkSia8NIg4vKd6nbvecxC8bXYCvHT/BLzLUJY7
         YCvTO37X47zhPJA86jqlOwiL3bsVZFg87XdjPJgkqDupHry89MLBPGJtMzxG6wa8
         OXOqPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgV1s/vErog7tnd2o8VXmGPNro9zztlQe9
         fe3nO0KgILz+6we8buJ4PdSACT2M2l09Ewn7PEUBMz25l7k8JW46vHsQaLwa0nS8
         ChtpvLleq7zsPFu894LOvD7hoDxA+8I8pnIcO18FvT3b+r+7EqZuu/zqZbuVyQe7
         dfsJvPUCyjyX1Mk8kD8CPfCVA7xnET88rqA5vAt+ULyEOKU8wu2ZPI8VRjr3g607
         WO5zvKGxwzx5GsW7XJaXuLNgbLuD2aI8mf7OPF5mqjzFzSg8jj1QvBzJT7y0tIc7
         ILkAPK6o27ubUDG74Qryueq2pjpgmOE6inXKu6d6nbt9KK46YnYcPHUiFTwpeaA6
         3mWevHv25rokBpQ8DwfBPE/xpTsnN/o8dFGzPBS1XrmvYZy8RZ2YPAM8jTyTNKO7
         ezi2PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgneZ+twf2w7stadA7L8zKPOXMIT29z9+8
         5TcoPItUpLvHE6k5PVrUPMq7tjydFTs8LSioPJg5zTzl5Eg96AG+umUJbLzQy4a8
         7oZovPb3orxvFFK8mygqvPjvEjtL0lC5I4aDPBOhkTzb+r+7EqZuu/zqZbuVyQe7
         ETgbO1iFtDyT/aM8IMi2PLIdWDgfEqs75fjtuxU7AjtuUUs8Mrd1PK6dWDwG6648
         6rrZvJn+EDz15oS86gA3urNgbLuDl7Y8zVuVPKQqfDwFNUk7FsX3u6eaDbtVlxg8
         zGhJPH/f6DuaMys8APpgvO7ovjtss+c7UjB9u6d6nbuDFW88mHd3PB+4Zzx4bgy8
         cziQvFPRCzxmrpo80sK1PFo9G7u6pZY8PNskPD/s2TtT2gG8o0ZSPCHLgzxkzBu7
         iPGdPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgYquLPDKUCbyiIby7QPYfPeXMIT3pFZG8
         eUuRuw/nJjyMa5w7yQUUPQCalTzV3gA97WfyPG3ypTxJL6y82qtMvGreQrwYQTG8
         5Wh1vK9xn7xIhwg9rMypvPjvEjtL0lC5F+c+Peltj7vXptE7EqZuu/zqZbuVyQe7
         BlOUOw5PTjzUBK08NEPwPB7ahDxRrjI8m0MSPLB5y7l6NaM8D4y1PH9cAj3Tse48
         ZcxXvFG4YTwNuRy8oKFBPAQJEjzyoS88QM0hPHzsuDxDHJk7HP6Wu3bQFjxlAH88
         XQyBPFSJZjxQfZg8bHRMvLNmu7sMDkA8YGwXO1N5kTo2m4E8qBkYPH0uizzjy7+7
         OFsYu3vgtDu6bUo8R1ujPMO6hDt6IgW6XckoPFPXNjvmdd26pHSIPFV2WDwn2e27
         CFqHPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCtM+u1bVvbvzvQ08LK4CPe/8kjwmG8W8
         JOBTOxKRgLtGMmO7a0qXPFTyjjzIE048PmWZPG15CrynVZ08vL5avCGGc7y6+Ym8
         pGFjvBB/SbzTqDY9f84vvI7nmjsyQyU8pnIcO1hOPD3b+r+7EqZuu/zqZbuVyQe7
         7T/Nu+FhqDu0JKY8D8ClPLIdWDjdH8W7owQvvPgcoTrwhZk8tuCjPDBrsjzw2sA8
         aCDyvIdmrzmSkce8ugszu7NgbLv4Xao87Py+PCqnrjwss1e8e72qvCz+8jukTbY7
         SW9TPNCigDvfXjk7Mnscu8POoLr/qO+8w9NIu6d6nbt9CCM7F2o3PCH7fzykojm8
         7ImlvH0LLjwtilI8znCiPPzgfruQiHM8FI4FvCQbDTwlS3m8AX87PML0nTwUjIi7
         +f9cPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgseL8PGr0N7wjdW+8Ht0+PN+t3jwxqAa9
         adtxusEMrzyR0nY8EJD8Oz4KNDzZoto7kr5UPGDhZLzFqj+7RmS7PcvDFrriHQa8
         i5/cu/FImLxlt028WL66vCIOLD3p/6E7W5PTu3KgsjzaX405EqZuu+ub5juVyQe7
         Wa9mPVAz8TwulrY8b6VuPLeYaDx+SJW74wuKPH09azxJKba62NXOO3EQTzkVlwY8
         6g5uvMpcgbxPLZY5UvGBPbNgbLvP+lA8p38kPAyASTpparC7I7WDPMHVpzwthOy6
         QQUnPAGZpzlKK5U7D2oVvKIaQLz4t3Q8xQa6Pad6nbteVvk73xWBO92JwToFzTa8
         0JNBvO/RSDwWMnk7eLR9PN16xDx3yrM7d0y5OExP7TzBfYo8/XhMvA2/S7ufutM9
         lGvauw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgRgxhPHaBGbz4//O65OdlPOo3rDywa+C8
         RyQ5vA3tEzyhBHu6pqOquDj8NrtfII472gVOPD9zdzyB7VG8jvlTvLIfZry6m4e8
         lqAuvJ/Ovrr9teY87zYZvCGbRzzILAk8k6odPLgGt7nb+r+7EqZuu/zqZbuVyQe7
         BlOUO0kpoDwCsY48mJQKPKH1pTyx1l85suoWPPrGqTrHUJM87wbBPIqH+DzjPxM9
         tLvIvIMVoTtMcAm8vWA3PBuVrzwucgQ94ZPZO99erjyEy6u7yGBFPPPc9ztbaIc8
         JCOGPKwotTz/geo8kGfuvD7kajmmeVq8RKeDuc7QijlI9Ag9Lf2bPB/Ukjy8NAa8
         geKAO+Pv+DtWG3M87ubCPGAJeTxEDAE8xiEWO731yDsIk9W7l3s/PLgbUDz6HzG7
         9QRKPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgyt1ju7oUEbxp8Uo8df4MvMArILyiwBk8
         u82ZuoqENTtL1Q68A8C6u6njJbs3prI4SJ+uusabertP0RK7Z7IQvDTgSbzHaMS7
         eAmou5DrHbsMxOg8m3RIO3i9wrp0wG272PPPt+ltj7vaX405EqZuu/zqZbuVyQe7
         7T/NuxS8GrynWWY8f0kYO6H1pTxrh7Q7V7NCO8r2k7vM0Iw8IZr8O9kssTsyC4s8
         TSSDvEwEQbwaN7Q86tF6u7NgbLsTVqI8IMN9PO38EDwBNHk50/vsu/f4Mzs4k788
         5qyiPDEStDxmhL08L2jGvDAah7yGWgA959GPO3G1sjx7Icg8hNiLPKhzqjyNGL+7
         v8qMO1STsrvaH4c8iSJ/PH8Zs7l4YnY8fCZCPKswqDsUpbC7AhDRPDbKlTwsQAy8
         n88LPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgMPWYO1NrG7zgccY7u1crPO/8kjwWawS9
         Be2Xu1EV6Tv8hVy7BkizO3Xd57smzPQ5gxHnOu6PJ7lfc4C8aiAtvEDwXbzTeDi8
         7n8avPLon7t5Tiw9N7WcOwl/Erxbsw+8fyNRO7gGt7nb+r+7EqZuu/zqZbuVyQe7
         dfsJvMl9sDwnZLg8BZHUOyURxzymDLO76ycCPCpwZ7tSQsu7MskavDYmNrvOvNc6
         7OvquwESdbmc2AC8NH4vvLNgbLs9YoE7qHiyPCLiyruVObK7MhWDOrrWQDthiJ88
         KDOmPH/eBj2Gweg8aOPtvNTmgLvMS5u6yU+fO6fgGTwPM/E8ahWmPIXBpTxfUmK7
         wU7SOu/5rjteHQ88T/QyPEGlsDoaLog8cMzZu4s0Bjx1o6K7gTOqux4KKryQPSy8
         wwuCPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgPuOLOzeUMDzyhne8df4MvMArILyiwBk8
         emklvIN8LLzD5P07Kk49vJulKbwQe1S8LQbJvCoXsLoADVk8nU7eu7slmrvduDM6
         UdXQu/YKpzwg6wC8rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryFs768ZSHPvMfG1ry0Rj+8GdRKvD78FTysZ4e872fuvPzaP7wxJ2C8
         7mVqPN0Ahbs21o65NH4vvLNgbLtlimy8ZMb2vD6N97wHTJG8dJIsvPESBTw2iK68
         blf+vFJ0fLx8gpS8WHGkPIM1jbvGmQC7BopVvKd6nbtqs6W84X4Pvd004rwe0la8
         kKo8vIilHTxpY4K85HngvISpK7ysZdG8vERSvBTpOrztBMs7PQx9vMmu6byQPSy8
         Zf7kvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgUwSDvMLmWLzBteM85OdlPOo3rDxWEwm9
         0f25PHVJRjyk2TK9RshIPa6GwzyElPw8Gy/oPNJvfLzpuRY9XbG6Pcc4Z7zJe4W8
         raFfvDodo7wImFa8WEyNuvjvEjuYzfq6k6odPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvEkpoDy31tA8OKD6PNK9grtGhXQ8mD7VO8dsCL0YHMI8vucqPLg5XDvJiBY8
         ktq0vKpmabwxfYa8q3oGvLNgbLtqRkw8DydTPPQYFTyikUQ8/ICTO8ye+rwUZkK7
         QtAgvB90B7ypOr67MCOWO3/THbwuqFu8ZAs3vKd6nbvFPIy7NwrWu0ufK7xSG0C8
         4AAZOKYrPLtMHTw83NrjOw/8D7wQ1908K8ELPVT6ETwIhEG9tj/ru7LEZLzEkyG8
         6FDJvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg36uWu4Zq+rt7o0U8df4MvMArILyiwBk8
         g8DYutYCQzm6uQG8UVAHvBvkQbw05zy8lK0xvGWFbjwB41k84y81vLtEFLzaaoC8
         IupOvDhROTvaAN07G0JQPLaST7zhOee7Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         8IiGuxS8GryoEu47m62eu1NVyDvIS+C7SnXCOn1j5rvE7a27BpqVu8H0Kburdb07
         flNxvAu+zLn8FOc8Q+66u7NgbLvVDY08WSiOPDnCLrvF2hu8QAiXOUF1ITrhSmu7
         yvFfu3u9I7r3gyk7aBcjvF+lQjz0AJa63ucLvKd6nbvrcBU8I8NZPLxv6rmZsIO8
         wXJIODmO6TrBQbK7HXQPuvhyCrzTZIA8qLhbu+ehlDrDlBq85BFbvJOniLyQPSy8
         09YaOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgt3evu5COC7wShl88df4MvMArILyiwBk8
         dVI8u1/OBjttfR28HPcovDbtP7xg+j28hk5BvN1Przy0Alk8zrA+vD4cYryOZ3u8
         ufFcvKme7TockXI7yDNhPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GryGRls8Ab9uvLeYaDxVVom7+DvZuizW0rvhL6u7YnnlOqCcdDurdb07
         BnUcu76zCD04IJm8/FRIO7NgbLsuPMU7fXQzPIQ3H7vIVAy8v4Z8O3U+47pWyie6
         thf7OXy7zzsiFgE8EnycvIzYLz2t+9W8M9Wdu6d6nbvF0HE8POWpPCnPJjtjWqi7
         0nYsuwfVx7qgMRq8hVj7u6xmx7va4tQ7q+EAu2T2FDtLjQ28ynsKO+/4DDzBXYc7
         /lQ9PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgSOXlPF/1Q7zsMju8u1crPGgvFT1n+QW9
         DfGNO/wOyzwyuYo8ut2HO6Q/gbqweBI7DoUePKSvX7z2YYi8aklXvAcmjjybx189
         jjwevHXqcrzU7zq8LAxfO+7aJrzhOee74EvsO1XeGrvb+r+7EqZuu/zqZbuVyQe7
         dfsJvIHdLD00/sY8WbgaPKH1pTxuXFM7pFavPB78MTwlbrs6lfY4OsKPyTvg47Y8
         O2TwvOkwabzIeJU9NH4vvLNgbLtdve889/WYPGz25zmzodG61SmZPHsJgzwg39C7
         QiDtu074XDtUZ6o72H7Ru5XK7rs6kA49gx/7u5rNFLvJkag7pAiqOjWh57vllQ66
         jAH2PB9YqzxPcoi8TKvFvISpK7wnOtK8Cpi5OqsYmztjOg+8rCwIOtj1PbuQPSy8
         JQUsPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgbO2VPAbuG7yvcbi7df4MvMArILyiwBk8
         NiE2vHFVIDz6kZ46SPAbvFMzK7ydhTu89ceavNohOzwy6M48Mebtu8iXPbwU+kK8
         6oA+vNchpjvPnwC7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grz9gX477DF6vCURxzyNcla8Awc3PPA/wzoWr3C834CgvPzaP7wxJ2C8
         7mVqPDtdojzik5i8NH4vvLNgbLtlimy8KCREPKbqJ7zXRty7FlquOwmxujlQIpQ6
         2ZexO3GiPTyVako8LOWhvKZg6jw7X5S8/wamuqd6nbtF6KI8OMasPIl37Tu3XFW8
         xdArPMb9kztGbA+8fKcrvD4OG7wtLZM87+pfvJXIOzwqH+y5VI1uvHkXt7yQPSy8
         glrLOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgdr1jvCcshrsteIU89dbxPOVyxTwFc9m8
         fskOvJUsB7rMghq8PFc2PIKj1zrMEH88SWmkPOBb0jxpYPW7QgXRu1jpPbxwomq8
         rtU6vDO4hLyIo3M81lOhvFjjHjwqplM7IqADPahEHzyPOv08EqZuu/zqZbuVyQe7
         8IiGu32JGzxWQYs8Gk+ePLBhJjyasx68tQY2u7PDAbzY1is7TLMePJUAcTz8MnY8
         LCbKu7j9ujzEism7myucu7NgbLsolLs7pWRaO+dcMzz6JVe8F5AzvMMihTmystS7
         qCKJOwlMnblCqaA6BZXEu0OD7TsiRgu8aKE/uqd6nbunRZI7xRaSO/+T3zvoaEK8
         aBgWvHVtLzulmNi7UaodOpTB/ruIGWi7se3Juwa3L7qnvly8Dau8ujktzTu6//E7
         wPvsOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCEHTuwPYNzpnLZ07gWJSPOVyxTzqzwK9
         9j8xvKlkSruFrjq7EL0vO4JD0roI7RM8CK0pPA4EQ7wyzPS7qq4mPeVa/DzdTAe8
         IRObusW/g7y/azG8haNivOr03TycWUE8yENMOhOhkTzb+r+7EqZuu/zqZbuVyQe7
         BArbOwVuxjxneYY8QNEvPB7ahDw1tBi8/bDIupDd0rvYJFC7zG6yO9kssTsJZT48
         A2edvNk5uztA0h+8XJaXuLNgbLuEGF88cWspPFIeAzwyZAi8ieDlutmHwbucN3k7
         pD0hPFCvJzwXUsY8KBT2vLv9cjyROyi5FD13u6d6nbsZXfo87L3SPDb6Pjz4l2q8
         Xm3du9gszzs1Sv27Ul0eO/Mdm7v7r1G7WRblun8lBjul6Fa8QFQHO4r+SzzLeAa7
         0KCJPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgWNSTvEGgLryyuds8df4MvMArILyiwBk8
         YYzFOiuNWDvlR8y8cE4lvFrGUbyQBD+8t25vvAqNXLoomsI8QVEKO6s94ThFSou7
         Us3Bu2SjkLs7+qS7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzlGxi8951wvN9nlTyer2+7ogycOwPyrbyANXM7+3Eou0v53DpKQWY8
         juuXvDRWOj0DrH28NH4vvLNgbLv8RZo8uiQYPGTnMTmP5S6827tluiMNsLuzFJM7
         Xn0XPFTBTDycMtc8nIsBvRw5+jxny9S6czsKvKd6nbveRgY9krC9PC07RjxsOba7
         ikAVu2LRLLzAmKU7uu4hPOdzPLuEy4Y8IA7eu9aIijsDPB287K2FO2hH6DvTQAS8
         DnOqPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgcnpfvKZALbxT+rs8u1crPNro9zxJJgi9
         UVDWu1cWtzuYxX28fvGKPJwG8rs0S248ilQjPHUuej1By3q81rxUvIGObLz0toK8
         JVRQvBf+l7x4/S+8nD4pOrjWqruYzfq6fyNRO6hEHzzb+r+7EqZuu/zqZbuVyQe7
         dfsJvKKoED3EP8w8IMhlPN9nlTyELuy7FcurO7k0h7xzm8Q7ozlvOu7Z2zu63L48
         LIbSvM3IZT24P468UT0lvLNgbLuCFek8xQyXPPKUiDv1Myq8VLCzuoEPmrthh4A7
         WvocPK2VNTwNv8w8n/v9vD5GvTxq8rO6L7DQu6d6nbsFQgE9Pxq9PMUXRDyNsxW8
         FtczutMQ27uq6+U6b/jaO8QLkLt5FpE8x1jfu0pTlDv5lhy8+fUxPH7WMzxG6wa8
         gMeUPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgzf8kvImtN7wuYag8u1crPOXMIT0Jywe9
         kCSRPP0fqDtDhdq8G9BHPWNJ/ruCIZ47vbe1PMcHgbz59Z28Z507vCjSIj3OKTs9
         ux9JvJpOo7xVlVW8WEyNuoGO07vhOee7I4aDPOltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj3jJs489u3GPPbMRbxkLsM8nhSoO/gS97y8O608XtQePE5evTskOm48
         IX1kvDU/LLuXxpM8rjLuu7NgbLtFgIY8mS+yO24vZTz7vOs8Tp5cOwMSi7x+OTU7
         AEvROiQfzrty/1O7G/uDO5gLE7wdLRA8uvjIu6d6nbu6CDO7pfqSunybvztXuw89
         aX/MO+Upp7wGxy+8dU/Iuz4OG7yRly+7aAnbO/u7TLt9MnS8Jdn/O0i+Wzx0Uw48
         292YOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfG9Ju3tnhztKluS6df4MvMArILyiwBk8
         XWshvA0NvLsk2v46GoyWui4xFzwa9MQ832tFPJZaObxf9pW8JXBKui67NTw135M8
         weyRNqBSO7x4SPM7b0OCvE7OMru9LNo7DRT6PKhs0btZBss8EqZuu/zqZbuVyQe7
         fZdXPBS8GryK8HO8GnMfPPCVA7z3kA28mQZau8LC07sVh0i7QS1XO/zaP7wxJ2C8
         7mVqPDsvYbzEJ2w8EkkUu7NgbLtlimy8DDV1u/akmDu2Iao7Tgsduw0ltrsUXgc8
         AhlzOzLGnbuuY746CdQ0upBbZLzNjSs8Vb/ju6d6nbsMe547M1Dku1zR1jvLVaA8
         eYuQO+pHQLxlt+48qOPVOz4OG7xMEYc7zrVovI5x/rvQNYA70J8SvLE/grtaL+O7
         il5JvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgP9Q1vH/YALyUg5I8u1crPOo3rDy95gO9
         vpwRvManQjsZ+yy8eEYbPALPaDsNrDI8CobdOzxvZTr6zXO87JtFvLfcV7yGrx28
         GC1TvMhe67uSey89VrjLuc4Agzp0wG27c/PRO7gGt7nb+r+7EqZuu/zqZbuVyQe7
         dfsJvKiyzDwi/688F/InPKH1pTwi7Ay8txiKO3OhDryp0ow7hnrVOyS/ITx5AJc8
         3QS0vLOJGjvrfOS72Moou7NgbLuWfKs8fP+YPDs9JTzYwOa7h7LhOdhjIrxD14a7
         V32rOmyesTsKUD484VZ2vHO6hLs2t0W6Syvguqd6nbtwZUk8a4NJPGntLDvUMVa8
         KZaKOjLlBbsOi5m7RdSnurm/Gjv6sYE8oFEDvGGgvjv5iOW7O9RcPPJuTzzzgvi7
         UOVRPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgk5NcvJWJNbycIL88u1crPOo3rDxjZAW9
         C6EhO5M5xDuGlay8//DAPPROrToWiCg902+IPKH9tLuELJu8NedmvJfEb7wrZYG8
         UylQvMXTPLwXuX09tMCdOe7aJrzhOee7AAM4PNKLujvb+r+7EqZuu/zqZbuVyQe7
         dfsJvKiyzDzTUcg8Sk6bPESrtbyStAI8T1ITPPsUCL2c8Hw5ROUEvDYmNrs9L+E5
         /vLvuzmggLoIpyG8NH4vvLNgbLtgIyM7dFqWOTkP0ru6Deg6dH75O10i/bwyFA28
         8Ah8vAuFBbywncq7cMnEOi/K1jqE1cy7KZ1MvKd6nbu51eO61oCFvPCHj7ynOsY7
         aUgfPC9G+rwjpug7FpL+u4SpK7xQnc67Faj6OlfCkzvKu7i8qxWyu7OAj7uq6Ca8
         8SlZOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgjJhfvKvOC7yiR6o8LK4CPeo3rDzT3yG8
         umIju8mbaDtdh3i8PI9OPVUz5zxq5iM90/QlPZkHFrzv9hi5Te4DvPiA6jw0CSY8
         bmAAPMnEcbw7gyO8zfvWvD0/Mzxvhnk8AAM4PBPmlz3XptE7d8LGPOub5juVyQe7
         /zs0PBt63Tv3urO4CWESPYzOBzubXVy83vWCuxwAgrukLIA62uvYOydTD7oTYG+4
         ZbBPu6XVerzvFB086tF6u7NgbLskYw87A6u8PPMuDzx32YK8KniNvHr8sDtiiiq8
         so2wuxvMI7z9qh28c0rMO/A7gLxTdUc7zYkDvKd6nbugQe67T69DO4JeGbt9PWK8
         ZIe4vDe1IjzxH028OXJlvFWXILx05LM4Vn0pvLGeCztEZga8fG7Luz00cblG6wa8
         FdNjPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/j8YvLdQLryr7p08df4MvMArILyiwBk8
         cw0XvJE/sTtwZ0C8bt2IOiH/Krz+XA68LvSCund/XbwbWGC8J0pMvAoTTbyrX2e8
         Yrc+vOSiB7xaAnw9m3RIO7jWqrvhOee7Bpu3O+ltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwK9cQ8oiqDO99nlTxluEO86Ji6O7ctP7wqGy+7FgKTuvzaP7wxJ2C8
         7mVqPLTYh7wAdzE7b/wavLNgbLtlimy8vG0ePIJ8LTsGaje8mSouu6y8Gjo5O4W5
         PNz2O6D7nrvftMC7CuYGPJ5zm7zoJgk95r/fu6d6nbtjmka8VFmHPKC8Ijw0OUq8
         /I+cOAaG6rrfTXe73dUnO6xmx7t4BKe6y21KueXb07rz5Tq6SEQBPLigGjzzgvi7
         EgGpPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgajfJu3dmFbxFCXU8df4MvMArILyiwBk8
         +/+Yuz9rZjuSYiy8ySc5vN+FYrxTYju8V6ewvKDkkbupJaM7XhvAu/TVw7rN3TU7
         hmIjO/YjTDx7/o27rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grz/xIq85wnTvAU5xryprcy7YLChO3hWK7wvSWS8WwKnvPzaP7wxJ2C8
         7mVqPJwpO7wLiZC6is0nvLNgbLtlimy8phgLvMECs7w99S282NjIO7b/NrzHfKm8
         h/rmvFJ0fLx8gpS8WHGkPFQxE7wRMpm7SzNUvKd6nbtqs6W8HU/IvIXDAL2ghOm7
         ByhOO+X13LvKGom8efPPvISpK7xgpeG8mLZmvFLkMzyIJYm8YfAqvOamVbw3PiS8
         Q8OrPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgpweTvJsy0rtUJLY8u1crPO/8kjxhiwi9
         M91QvN7PnDsWLyG8rCcHPWYAFDzHHOo8YOm4PPiRfbzvfp28+ZAYPgHuP7x8T4S8
         yUVvvAISrLybTlq8LKfuuwX3WzwL8LQ8UU4RvIIf5Dzb+r+7EqZuu/zqZbuVyQe7
         dfsJvMl9sDxU1c88sc3cPHroZrzmAji60Q/RO06XzrxNnLQ8G0gePF+lNzsvbDY8
         Ajm2vBwFdryWaI28UT0lvLNgbLsDi4884xSZPIoMTjw2WdM7p87sO1nfE73eCpC7
         miIovL7sFry/xu+7kl+WO07dF7wlygK7HmAtvKd6nbtJMae7pM9DvE6XRbyQ9ao8
         gTNMPHpnSr3GpeE599YcvGwgJrwt6nm8al+gvCu/Njuw0qe77A0hvEDpBbyq6Ca8
         42+Euw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgGSmCvL8zm7qAVHQ8u1crPOo3rDwWGwi9
         wpg2vMKQSDraoPW7lrYIPflcVzwuEe08n3LJPHKtSLw82fo9DRTCuw3Lc7yZN4K8
         ks5UvK4Sp7yY7ki8sWJ7ux9X7DsGmcY6GiIEvDGf9Dzb+r+7EqZuu/zqZbuVyQe7
         ETgbO6iyzDycycw8Wj3gPHOxJLyj5lQ6UxGXO41AsryvD8U8Z64zPOdzKzviXUY8
         rBC2vH2mw7tfZGS8xZSaOrNgbLth9Jk8FgWPPD5fRzx+BBc8klfNO98y6bwmMAq7
         4/nvu77sFrzv3eW72BVeO96XqbuW5Ni6d64mvKd6nbsTIqC7KzVsuzTD07tr7o48
         mDQtPIlOLL0E3h88LXbzugiL3bs3bPm7Ey5SvHHOfbu0c5C7rQ1yPNDecDv6HzG7
         +ZSPOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgbzuMvBOvTrxCNeY8JfLyu5Zr27uiwBk8
         URABPVOCHjzMfVC9YSc3vPc8GbwpLhS8IgYevHwT17thJng9f3Pgu3ebFryvleq7
         UnHyu2wU2TqpgA+8G0JQPO7aJrzEySu8Kv9FvKhs0bvb+r+7EqZuu/zqZbuVyQe7
         7T/Nu/D3Oj0be7o8oZw9O9n0xLuayaM8fMH9O17FJr2vLrs80WYcPClraDtwSF48
         AfG0vKuYwjo6woa8rjLuu7NgbLue5dg8wgzOPO+NOTx9nTc7sEKru2CXdbwEioc8
         IcMLPAZg1brMDtg7cb1jvAxMbrvRRyy8JTzlu6d6nbvFMmI82F2BPMjYPTyTA6y6
         a7REO+wqZLw6UM483rx1PBWGR7tCt8o8ENDgPCPXwzs5ViW9u9fPPEgMFjxG6wa8
         UFmwPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgS/UwOz+rCrx9Tto7df4MvMArILyiwBk8
         sMOsPD9upzp/kTK6wJ0tvBpCRbypTzi8GZRAvCHqTLsXiE87t2ddOzd/oTocCxS6
         OSeKO4Q5FjwbFwa8G0JQPO7aJrzEySu89NI4vLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GrwG2Zm8HhuDvEkehju0NqY82rjqO4vE4bt+ON88CuRSPGqmGzws8qY8
         PX13vMuHb7w39Y88B3DPu7NgbLs1X7g8pmF+O8t6SDwVaH48B7eIO6oDd7tBCq08
         M4UAPHCXXTvUYS88xh8LvGnFhrwZna87TbD5u6d6nbvuGH88HyVTO8CAETwoc7o8
         XR8JO95jDrtNOSo9lt+ePIqgsbr538w8Tv9PPPq6RjwXbDS8pyvTPE53QjwSlRG8
         8pQPvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgxstePNYG6DnyLke8u1crPNro9zwdzwS9
         gakvvHYjMTsIgZA7QAM1PL/yvTwsbRI8PfaDPAgcfLzxOFy8a693O5MLoj3dYt67
         IWZCvE15jLy7b0+89AtMvAX3Wzzp/6E7Ny9FPHKgsjzb+r+7EqZuu/zqZbuVyQe7
         8IiGu6KoED167Lo8tjaMPLeYaDyCORu891HaOx2pCzzR3mm6h5XaO47fBjtaZ807
         qBgVvMA5r7r1QfK72pvsOrNgbLvCLtg77S8BOwHUtDsBZ667C0pwPAq3ojyKGhe7
         uzinO5+/lDtNfCc8pDGBvMx4/rvINkc8tbDFO6d6nbspdlk8XDEfPPYAbTo0I0W8
         mh68vNk+TTz28kq6LqVcPChRczumo4K85yjzukLW2jxQz2k88Urquw/GrLuLGSQ7
         ANpzOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7XsEPdoWS7wo62+8HPG+uv+XDjylmwe9
         GhuFOhUpzjzL/Iw8Y7MCvHTmB7y8HwO8hIoZu7buCD3a3TC85fZSuz1j7rs8NJe7
         KhaFu8pwWLxVMii8aXsMPHi9wrpbsw+8h3oevFXeGrvb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj0sqrA8Xn5Mux7ahDxyw6K7ipSYPMkuVzwtVrk6WESmO2qmGzzm/Jo8
         +oz4vA1PljzzQSM7J1F8ObNgbLsCVNo8wVifPEDMoTu//qq7E3kqPPU7ljxF9uy5
         Vn14O9x2gzss1yI8tOFrvIe+ubtiszM8koqAuqd6nbuAiT08//QpPAeAMTugUGO8
         5Dryu2pF7Ds6FsO6AdYEPM3Oc7v7lIE6cizVuekXuzwtZTI85lsiPANMMzxQFGQ7
         LWZAPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfGtDPOHDJDyAaqu8df4MvMArILyiwBk8
         olAduwkjfbxoELg8qqchvLAERLyz0D28gO9qvIzsAryIZIQ715KUug8fCjxraqs5
         nQcRPJ2XyTu3SvS7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxNPDK80qlJvESrtbzkZqS78u2KvHYwvDweI1S8xfZ+vPzaP7wxJ2C8
         7mVqPOB22rujTZG7NH4vvLNgbLtlimy8QhmNvOCgK7ys6kC877yHvO20qzzkUVa8
         52Q4vFJ0fLx8gpS8WHGkPBElB7y6LhG7IeVIvKd6nbtqs6W8vNaqvGNpkLufHOe7
         YOyFvEX5tjzomii86hkBvISpK7yQ4KW8oCcAvP36c7zxWIU8g4ZavPA6ibyQPSy8
         3iOevA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgGIygPF5oULuqrFy8VXmGPO/8kjxaUTC8
         G1eFu3B4iTv44VE8WeISPMt0TD1b8Fo7SLFVPM2DpzrQgSK8hlSKPLXnAD06eDG8
         v9JJvFiSiLyXYDm7t4IkvIpfZDvILAk8ytYqPGdDYTzZO008EqZuu/zqZbuVyQe7
         YaFcOf8YaDzn+7e7iBJ3PB7ahDxysEu7lloRO1UokTzWHqk7QzMWPGAtozzTse48
         8uPOvMNGAjtsKeu7y6+hO7NgbLtpr/I8S6wtPFddHTyGMIm5V/VQu8ZShzwYJ8Y7
         xHMQPDSw1DwX+ac8Aut9vKgzFLy4v5w8dIrXO6aZpTuYF2M8sc7EOpg36Dtb/wC6
         hH5svZscBz3XvKg8grAJPZbD8DzvD967nJKsOqi9ijw8os87NmAZO+KdvjsB/Iy6
         ZBeVPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7kifPPjTHrwrdtK79UwEPO/8kjyT0QW9
         3hgovEsKNDwVyBY70iKAu0BUn7so5qC7YGCaOyP+YTnYd4i8FhZsvCKvabzBJ4a8
         HXpcvF6eKLwJfV49AAGoOwl/Erxbsw+8pnIcO7gGt7nb+r+7EqZuu/zqZbuVyQe7
         dfsJvMPB1DxkhcU8gwSKO99nlTxL4ee7TrmWPDo5GDybqx+83agRvDYmNrs2oPc6
         6mxuvJsqzjtpwZm8NH4vvLNgbLtPplc8uNeuPH4MiLs0PKq7pRjLPJg4dTwu29e7
         2Ib+u8YpPjr1ZKw7XXApvE1szLmkMY47sfdDvKd6nbum+Ao8lzXjO+a62bvzhfa7
         d3iZPK8tRDwN/Nu7oaQRvISpK7wQg+s78IUFvJ/3WDxmdRg78p3UuoOMr7uq6Ca8
         jZSAPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgHr3XOeuZ37vuuuE7DxiLufQNQTzK8wi9
         kYwNOyfLLDhjdyC7uw4GvLUOqjtJai889q2yO9/9dbzRhZC8G4ErvFP3MzsDXJQ9
         iMsRvKtPk7wQHVy8Qiy2u4pfZDucWUE8Ny9FPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu/D3Oj23acw8i5cQPGKDtjwjMCE740AjPM5yuDruaTK7h7BTOsKPyTvm/Jo8
         L9O1vEW7gry1RpM9HJsLvLNgbLsDfrg8LtCMPLRDt7q4nbO6PbuePM4EXjxRv827
         bl7Gu449sju+NkU8sEdJvJc1FLwt9ic9Y90BvKd6nbtOflA8ePJBOwx2+LuEsvA5
         C4blPE4wnjxU1Zm7wv4FvFWXILy/HmC7vy+ONyE0lzvhsx28DROFvB7bzryQPSy8
         hqjmvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgE7qeOxmWHLy69sM7zEa3PN+t3jw62tM5
         urrPu4NJ7ztKSoy7W5fCPIC/ELsbTj46V/CiPP3juDkPoiC8WRNcvDQ+PLywxWw8
         3Y2qu2dmNbxc35Y8If2Iuwl/Erx0wG27PhyKPAdEQDzb+r+7EqZuu/zqZbuVyQe7
         dfsJvE/tgjy2gxu8gcKfPGKDtjy03si7Nl5APNqkmjqSESY7mliEuWX7pDtVcy48
         zyUQvAoK3jqbxgc8w10qvLNgbLui7vE7EPGdPALjFzvWz667rBq8PIcdQzz6WMC7
         lbDouyoE1jphVhw811OFvG4e9zcCnAo8xLpNvKd6nbt+snc80EpWPHN8v7ua9gq8
         5aqTPB4NLjzdx9a76LfXu4SpK7ya/KE8Apf6u3/9+zthbK+7TUEHu3oOFbyQPSy8
         jsgKPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg20gKO9mZYLzFqlA89dbxPO/8kjxykAi9
         5YCou4YKkzxbfz68b7GMPHo5AzoA+Ig9GYq6PBdkgLxcCaa8kBRovK0Id7xUYYq8
         LwdqvEUTmrxaW6Q92LFRvLjWqruYzfq6GM2+PPlOGz3b+r+7EqZuu/zqZbuVyQe7
         dfsJvIA/xjtKms88vkWxPPbMRbz1oiq8KQabPEvs1rxH7Aq7F8kAvMKPyTtm2bc6
         y9X6uxl4N7wDWB28UT0lvLNgbLtUobC7g1LbOwbGyrvwhUE89GXGOwujMTvxJZa7
         AQvcu1eAiLsARTa7WBnNulQqWrxEjoe86alGvKd6nbujRxQ7wKUivIuIqbsAJV46
         yBtMPG3s37sbqsY7EpWnOw/8D7yMXFE8EnGqO+6ELDxrSZy7dnkPPIGsm7nePhy8
         QzfjOQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgokKfO/g4Iby8WM07XYS6O9+t3jyBNga9
         lhWAvBbs7jszYbi7hRLoOs5ze7uQZT27m/JaPC4USz1XIxa8zPRevEXqdryzMIO8
         6ItqvBZYmrxALqM5ekUbO+7aJrwODa+7Bpu3O9KLujvb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj2z+cc8JgE7PEkehjvZ8ui7nvxKu1bK9Tq9pms6rFH2OpK6Wrurdb07
         VAjWuwpejTyNXei74RwgvLNgbLttWjA8GMixPLOnCTyA1Aq7IGtivGaAIDz147o6
         Kmc7u23rWLtxRPY5cQ3Eu8fTOzxPoyG8sm5EvKd6nbuTdvg7qka8OxYnHTsRY0u8
         9e73vCFsYDyG5B28S1cvvFWXILxE+PO5VOwQu5GOpDuvPAa7ui/TO/fpGruq6Ca8
         vEM8PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVStLPNTIPLx3+s06fQnBPOqDczxoDuY6
         jxVVObk4rDwkk5C6ueGZPLXTLzoO/bM9XGyRPOk1WrxcvIa8O+hRvPsZxjyQhCW8
         fs0pvLVYa7xs0hM9mw/Yu0pG/LsODa+7q3SkPKhEHzwj0pg8EqZuu/zqZbuVyQe7
         dfsJvO5o4TuOIWy8sT6jPLBhJjylgjw7iZd1PFxkJLwAku07BUHTO2ML6DviXUY8
         z+AtvDvfjbz7CgW8UT0lvLNgbLsYq0Y8CmGSPEjODTyfnBQ8RykLPDFQdrpQZZi7
         21AMvC+ihLuOihi7P+CMNqzjULyckk688WFKvKd6nbsTNFS6CwoZvELW6rt064Y8
         uT1cur2OEjyl6U280BIsvGwgJryqEuO724wivB1voDxorNa85ZYWO+FFaruq6Ca8
         OYjSOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg46B3PDJWGLyVl0y7df4MvMArILyiwBk8
         ndpfvFx3Ejz+aBe7qXcvvO8MNrz/VmO8NYmZvJaMDjwbQVo71VjhuiyHR7z69Rq8
         DzUVvFLlkDyifio6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwtRw67tIOKvLeYaDyki0y8m+IuPIO8xroNvQs6wkvgu8R/hjsTYG+4
         DSaYu1SZGD08Hqu8/tsVvLNgbLvj8Iq7cwtyPFrXErt5WsA7uSOGO2r5rzsumu87
         3+Qju+runTr4wsE7DUwyvL/sKz3TdMy8GS1FvKd6nbsSgeQ74LAPPNujwToToxC8
         KDT0O7hLOTt0BNw7ctN9uyeFFbzNfLs8K4Z1vN1DLjzRPYW7K9mUu5HF/7uQPSy8
         nTQkPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgmsZBvJd1mbuJ+3c8df4MvMArILyiwBk8
         1MxAvNEDFDqVUNi73V3AOh3ZiDzyHek7pmpDPP4f97v1E5C8VppTvA19Srwt1b27
         RITJPRaFDbxcKQS8Te9tvAX3WzzW5KY8BkNZuoAOND3aX4052KxVPfzqZbuVyQe7
         7T/NuxS8Gry/KDw8EFhjPPCVA7yHAgq8X91dO6BiCrzRhAi8abEbu/zaP7wxJ2C8
         7mVqPBbdmDz2mXK8cbetPLNgbLtlimy812wxPE/qQ7t9m7m7nNUOPG+7d7wHai+8
         O7+Du22eAryOihi7qUiIutH/3DwXo5+8osO7PFN5kTpkJ1Y7AdvIPBZSprspRwa8
         Su6YO2wmrrsrLk28l17huz8PFD2QI2s8LKL+u8YW7Ds2Zzm8qbxJvE277ru3jAc9
         EEPWOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg8OQBPYhs1LsA66a8df4MvMArILyiwBk8
         00ctvOZfRTwiW+87v/Gpu/LWE7yVrqQ53eoFu2OadLx8W5W8DThXvHBiRrwRRW27
         l/83PUaJUj2jMui7hdUGPAl/ErzhOee7yOvtu7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         BlOUOxS8GrwcOJk8aFMWulNVyDtnklK8PHVMPDxPLDtTFB+8/8Hau/zaP7wxJ2C8
         7mVqPLvqi7xWX7K7eZDUu7NgbLtlimy8Zt2WPBH/LLscqXS85z42PD0OxTtM9Wy8
         OuU1vO91Tbyt5mO8L4aEPBiZj7sHBIA8hJkSvKd6nbu0GHu8Qly6u8qV1buUrYK8
         2cNBPP6HuTunaEW8lFcXvD4OG7ztdHq8f14AvM+TBDwd1QG8nTQovNP/DLyIWMc7
         DJyNPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAguTQcPfPy37ucFtG8df4MvMArILyiwBk8
         a3BJvIonVDzJItA7904fvIjxPLwdnyi8FNxkvMdAc7utSH88lBe/OvDvh7sJD6y6
         irzhunYwMLqjIdq5rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryyCKa8iC0vvFNVyDt/fF68MQdsPBj/Ajzwy168XMyJvPzaP7wxJ2C8
         7mVqPO5oGrw+CCU5NH4vvLNgbLtlimy8LFp8vKriULzUC4q86K1kPKURlzubr4q8
         xuZsvFCZabx2H4i8abeYPET0HDrhHUg6MgMdvKd6nbtLhJi8fRcPvP2FILzDk3e8
         wMZTPIar7Tvt02m8opyKvISpK7zTuoi82tBtvA7HRjx7SGi6/SAsvDYburstN4O7
         hVWdOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgl44IPPKDSzseXiu8df4MvMArILyiwBk8
         x0jJOiIIRrzL/Iw81GcCO2VdBz3GFl+7TEwkPFHzsjwWxii8rpz0u9eqTLvIv5w8
         JmwyvCQlgry2KE68euCqu7jWqrvp/6E7PhyKPE452jrb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Gry0MHu8y3ZEPLeYaDy3Lbu68TIMuz39BDz7kwC81qecu/zaP7wxJ2C8
         7mVqPLuZPjyRlv48X85Ru7NgbLtlimy8hJJ+PAEzRrtdRSG8iQZUO+jPzju3Wy28
         vKP9u6/yIbxUtwq8kFn4O6u0dDwZFKY8D5Xfu6d6nbsT7dq7PRxtPDe0pLs4nAy8
         Ce3nO4nySrtA9Sm8EwT+uzZM3Tv7o6s8A8Eku9g31rroSAE8jqhHvFz/YbxChOi7
         8FtVOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXe+guj1A8bvcUBE84I7UPNro9zzBxhU6
         P8PmPAKhq7tQrge7hHpmPcy6wDxYMkc9KfQDPS9NLzyB0Ke81TlfvCrGDDw9kYs7
         l8r4uwhyErzPneo7/9qYvEpG/LsGmcY6028uPU452jrb+r+7EqZuu/zqZbuVyQe7
         /PJ6PA3ieTz0/ym6KvIDPd9nlTySc4Y8Yeiqu2oSPbpLUog89ZZ3O+dzKztYEoM8
         rUUWvDyyCzwjWd07clEfO7NgbLvqiJE8weeqPJCEfzux5fg7Gi9Yu7CRfLs5f288
         PDLLO0AOJDqorUU8KwV6vH5HwzoUvIQ8CRk8PKd6nbuMWKA8wzcJPfm63juz3KE8
         Op+UO827lrwf6F48SFlQOwc60jvrUdI88Bf8O1aQSruP5Jo7UffSOyAXtju8rrw7
         kTqNPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgucjrumlCP7wOU2Q8df4MvMArILyiwBk8
         6QUnvOD0Ajwj0Ra8EthvO7qRNrw2w7u7J37SOg0JUj19fRW8Vi1XvHEubbyCcnu8
         76hXvK6BYLzraNG7LAxfO0pG/LvhOee7LeqCO0452jrb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grx+isU8xOvZO2KDtjw95lO8gYgBPJOgA7ygUfy7n0gkvPzaP7wxJ2C8
         7mVqPLLfRz3+LJO8T5jDOrNgbLtlimy8X1qjPMyzM7xqwkO8pxuTO6rLObtqBTC8
         FrVAvEoIMbyZGSW8F0sePKTgRD1mwjO8Dz2Lu6d6nbvrcxK8fks7PLpLOLxRAmy8
         SyvrOyo6d7uXiwG82zw6vCkeMropgqQ8cU9QvFp4CDy1mxq8NLkEvIsCGby3wE47
         Md+ePA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgtUh8POWfFLyQW2y7df4MvMArILyiwBk8
         7DQJvC26KDwMW7c6a3/vu/AzI7ziI2Y8pHLnuysdbbw45ju8J+Ffu+/MNzxHaTM9
         u83hurB7PLygNEG8ehP3O7jWqrt0wG27geKeu7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzxXJM8RlTmu7BhJjzdSSm8hsYxPFubGboMskC8nlMwvPzaP7wxJ2C8
         7mVqPI8CgLxcWaY81QzrurNgbLtlimy8ZuMvPEwoJ7zGo0i8rcsKPJ4HMzvadX68
         sdNUvFJ0fLx8gpS8WHGkPF/agrxMKxA8ZzoJvKd6nbtqs6W86lDjupIhN7xTVXm8
         zBlOPLq54zuJUFK8lg4svISpK7xyXLw6c3gsu74KX7sDEsQ7GYrJu6nuILtlSuK6
         UBMNPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgNTKyO5pCL7ye3to7df4MvMArILyiwBk8
         9HJdvHDi/TsB2rO7eWEOOjKRKbwB0p27RzYoPMAI8jwdFZu84Q5wvOJDebxl1428
         91RvvD3umryZevc89PL5u84AgzqYzfq6GM2+PLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         ykf/uhS8GrzvIs48isVYPLeYaDztxx28dT2RO8P/0bsClbm7mFseO/zaP7wxJ2C8
         7mVqPAm/kjxGVNe7TEAyPLNgbLtlimy86gdpPM0PpDslfTK8XHCguxDmTbrHmyS7
         unqhO7A66LvOOgm8tK3fO38ZJTyx3Fg7KywzPKd6nbvG6hq8YmZgPPXgzjvwr0y8
         dOSKvGeP7js2CbC7qY2SO0/xpTvWKUE7SnY5vJrH1DuIvBK8ARWEu9xh6DnGipi7
         1qAzPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgPS6NuzOZFLyrYlo8df4MvMArILyiwBk8
         X3XduxogejvX5w+8t5jBu1dZnLsEsKi77SFEO3BjvDwGqnW75LUmvBSgTrxsPgi8
         03dOvI/tbbzmr1k8JusNvE7OMru9LNo74qCxPOltj7vb+r+7EqZuu/zqZbuVyQe7
         YaFcORS8GrwTfEI8oZw9O99nlTziEZu7H++9OzUSDbyBYSg7tSajO+hd8rosJXA6
         LNLqu5FHZDxvOb88J1F8ObNgbLvsoNw6Otu1PKUmhjvIl8e7IURKu/a737o4CwQ8
         u9w3PCte5Tu9Tmk7rRlUu5jV3Dst56g8zNjQO6d6nbuxK546vKgyPLsBPDxC6v67
         Opukun+P8rpal+27iBg5OxqKKzwHyFI7fJ0KO/UvvTvtHhS8EUJPPC8GDTz6HzG7
         lNDFPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgW0OROVc9F7zUnRw8acGjPNro9zwWm/w6
         A7w6u/0fqDsYHc27wgNrPHRlyrsl5cU6kaOUPGk2Uzx0vKC8IMQbvL7BDTweFe06
         sb4DvJXpOLwZGLM7mw/Yu4GO07vp/6E7WbKQPFXeGrsj0pg8EqZuu/zqZbuVyQe7
         8IiGu9UWpzxYWLC5S72bPCURxzwhRt06PbLRO0cTubt2Bt48HFGtPHeOmzxMTQQ9
         QlcjvfhQNbuitXM9Z5l7O7NgbLvvUB09A+f8PBbtyzybo6+7cSLIO5xSrrsUDtc7
         Hf8DPKeFxblLIFQ7FqgdvPPqKjyvbRg9sqqkO6d6nbtH8+o7bubgPF2ZOTyo5wi8
         /fnIO2WsWbvxTkA8bExBPMssXTudOLg8tlsIO8L5rzucFwS812OJPB4NcTwsQAy8
         KNOwPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg0l7IOwG4Grw7NZw7df4MvMArILyiwBk8
         ljVtPYs+4zvLegg8FAsPvDp4JbwgZiC8zT21uogzYztz7UA8Ub2ludqP/7uAUBm8
         /f+8O/h3rzq/9I+6b86BOur03TyYzfq69NI4vLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grw3wCe8qyPYuo8NAbtoZXI9bfkOPOMwHTwcIsI5UeEYPP8QEzu2XXs7
         Iol2vIKlCj0v50O8nUw9uyy+xT2FPB08K8QfO++K4zsm8zw9W8eBPPYAsDsFAwY9
         zk0DPUXSID1L6ug8j/ATvROhbz21+ug7rTr0O18jYj4h22w8p5egPF8ByDwwe0E9
         XqYOPLQVODwXhXk8bh3KPAMBJjxlIMo7o+FuPWloFDyRMe07YMsuufPZITzLeAa7
         WT3+Og==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7cxHvNzHj7yidu48BjyQPO/8kjwpXAi9
         Nli6uaB6wTyxpfu8JDqWPHOXxju2Xkk99kazPPOphz2sKZC8A+xevEhKcLzsBoK8
         XuddvH4QqLx4HVe8JusNvAl/Ery9LNo7Ny9FPPlOGz3b+r+7EqZuu/zqZbuVyQe7
         dfsJvKyDVjxDZM88WDnXPEkehjuoBqY81aOyPL/KUbyD4SA918IZPR8kUz3jPxM9
         CWMnvVzCoD0b7M26+d4iPCy+xT3IXGo8sOn2PN098Dyrak4979hjPPeLFTw5Ptk8
         6wHwPAofDj2OFtI8uGoMvWrgQD11/YA83c3zOybtPD7EAIM8wYuMPJKZtTw6oSQ9
         xRxLPEYk/DuHU8U8cebcPOtbXTxLfdQ7lN4CPR6PkTypu2y7r81VPRjtKD2Hqfw7
         ARWYPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQMGaO0kcQLxyZAk8QPYfPe/8kjx9gxO6
         Sk7XPPPknDwCNPm7qHaFPUfGtTzyE3o92zwOPR3N9To+U6e8XBotvEAkU7zR2VQ9
         iUFhu+4OTLzhrgu8XpPtvPjvEjvp/6E7oLvfPBPmlz1jtxc9EqZuuwRqHj1212g9
         8IiGu7xoQTtpgdS4xB0FPUkehjsNs988lm0/PCW9KLunnJE9c/4OPblJ6Twm2cI8
         OhL1vJFeZD16UJy7EkkUuxuVrzysE2g8Yv60PJReCD1HQeI8odgAvPuJZDzGkhw9
         K4AAPTUwAT3ifqU8CWnavDzH9zweUSw7pA3WO9tj4D3P8TA8+oNrPH775jwiLBc9
         l+YVPEtQFzxKyD49mdALPWAlPDyegMo7gouzPAbRgzwaFOO7+rSMPbD6NT1Plp06
         ibfPPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgwOHSOqXZirv/HEw7aYZaPeXMIT1H8OS8
         60TIPL5XarxUjDc8VsaOPaVwUj0U2BI9xHkOPTYw/zvLOIO8dm9bvODPd7zWX4K8
         PuRcvEXHF7xI2DY9dxUCvepScDy9LNo7ga0aPROhkTzb+r+7EqZuu+ub5juVyQe7
         +3w6PXD79TsOWb88SQUBPUkehjsNUKw8UzBOvN21NTztGSM9MJ0APcEXUD1Fx9Y8
         qYmcvKCQBjwHNvW7BeofPSy+xT0ci1M7JcqrPFdt2jxckH08SBcUvX3IEjzEBd08
         UTe5PD3xxTxWh4Y8WMdMvGQ1ZrvwJxe8oJWGPLuhqjyYC+w7jkBnu6IMozwyvpo8
         7thVvOxHVry7xnQ8rdtiPBhuaDw7T8A7wKLgPBa+T7wM1lY8ywk0PSiEFz0biic9
         TiOPPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgsyMXPL6QJ7x5xz871698PeqRCD3fsgi9
         N3AwPWlYgjw3Xik8HPA1PaV47jwsxbs8xm8oPcPajT1NNZ28QZ9qvP4EfbzyPI68
         SGZnvAAbp7zSK1e8v87ZvIpfZDsGmcY6JlIDPDdFxT3b+r+7EqZuu3Myuz3l3zI+
         /zs0PE/GbTs7yc88pF/vPFNVyDvvLxo9TJ+BPPWFNLrF5gY9RN7oPK1EDD263L48
         byz7vIJ5Nz1hNYE8J1F8OQYarD24+QA8oVShPAoGvzwYxE09AM9mPFaODzxg78o8
         sdnXPF/79zzawLU8bCPtvIFuPT0rcCU8QnC+O57SFz61yU48ZSBaPHKDpzwLMx09
         IKhOPAs7rzuzEpg8ERTGPPLMjzvMzes7oLpOPf8xQDwiaNM729cDPcRxAz2Hqfw7
         onCHPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgddrJO1wEHLx8sJ07df4MvMArILyiwBk8
         JepRPSpN8zuhreM71gUgvCl4OrxSUS28uXSuu7kHMLveGnQ8GFPDOwpkx7tfp827
         eH87O3CYDDzC0cK7ehP3O6vyfrmYzfq69NI4vLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         ykf/uhS8Grzwbm+8MjDMuzZ9RzyotFA9BewbPI2XCjx4RAs8MtGmPLuF2DxKQWY8
         LMSJvNZ2yDy3woM8CS6NO2InFj4/fvw7tu+GO8BJcDztgB49gkuRPNpgAzsAMiY9
         TCMFPU3VKD08rv48cPYyvalygD34VMw70XHnOtWo/D2KwKQ8EJDXPPRf4jwKJCs9
         CroqPA7mLTwpFvQ8A4EDPcKC/jtJ7U48qp5SPYURFTzTk8I7NW8IuxPIFjyQtt65
         O+IEOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgvVPsunV/STxTeDy8L8zKPOVyxTwImOO7
         6XTGuAYCx7xj6ZQ8B8AcPV6biT3txQk9LXAFPWGSLbx+ddW7723UPOnNlDxWUcW7
         L4PPu2J8ErzperQ6dxUCver03TzZpBI9o4dfPIAOND2Y60k92KxVPfzqZbuVyQe7
         ETgbO5LcRzxKoAW8LRDpPLeYaDwMWpY7lO+XvFCtajyI2kY9mpcePavMLT2Ho/48
         mKaXvEMlGryr1E+8i5rRPAQJEjxUlnU8W6TlO59OED1QRZs8oCVPu7GnTrvPYio9
         s08TPcfcUz3dags9DavIvEYwj7zWjRE7tT36PAzQoz0EOLc8o8IgPP71Aj3QV0s8
         1kYdvDR/BzuzpOQ8oPL3PEmcNjyk9ou6/BuaPG/oWLuPbxk7lrWNPa5rSz3iNCY9
         jBhjPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgs6CjPNkaIrywb9q7pqN7u1KwJjtmFAm9
         YuRzu3ENUTx/lOA7V8qVu02grrvY2eS7DiOGPP4DDz1keRm7uTZGvF4Sc7wZnoy8
         juxuvBrBory9ZFk8sZSfu1jjHjzp/6E7Bpu3O6hs0bvb+r+7EqZuu/zqZbuVyQe7
         ETgbO/D3Oj0yP8g877yTPKH1pTyKvZo8mC50PNhFlTv4G4c9GZ4kPUSg/jyHOhk9
         GAgMvbCFWT3HFsO8OSerPLNgbLuq3ug8E5ACPYrrIT3HVqk8Ue6ZOiHDETxko3g9
         W1UXPTflLz0Kmyo9mB3/vDqQoDzl8oK8TJipPOPc0Twc7/88Zzq9PGkyEz2c4Uc7
         M3ksvIyAUzwyoFE9ruHSPALlYjyRBTU8z1yAPAhzVDzrczY7OBE6PUyKEz1Kz4U8
         gymGPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgb/moupAMKLwqg0Q8QxToPOo3rDxx8DI7
         QBY3PT4nBzxlr228RR7dPO/XRTy6RJc9j/7VPCMXujq3MJW8TR3wu8/27Tyc4Po5
         jf0SvEMdoLz6T/076UiUu+7aJrzhOee7I4aDPLgGt7naX405EqZuu+ub5juVyQe7
         /zs0PO5tCDzoiKa869u8PHOxJLyKjTk9ZW4QPGlatryJu/87hjPbO8KPyTvJiBY8
         eif6u1wMUboR2PI5dCJjOrNgbLtiCKk7MPKAu9wzIzt+QR49L/9ePLGF0bzfveo7
         6V/nO8Lpmjzv/3c8Rw6su2aLzbobGcC7fPCnO/z3STsdUoo4ohZkvIBkObowusQ8
         reAPPAtfUr2OZYi8FT+uvISpK7zKZva8JV5lPaTgHDxM8N07APcQPIXXsTx1d6Q8
         9AJtPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg3rjIO6e6G7zfDJ47df4MvMArILyiwBk8
         l8JcPYNJ7ztFdPI7Ao0hvLQ5J7wBdyW8USiOuy3sBrrDSRI7B92WOydj0bu3ipm7
         VhEIO7lIMDzUMAq7ITDVO3SHCjzEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         ETgbOxS8GrwYfWC8gATJu3OxJLzhrDY9lPJGPLFwqLtMzes87SGcPLuF2Dzm/Jo8
         l6mQvEHsV7zflQm7AISEuiy+xT0mItc7NMfOO8OUdzzGJiQ9o9ZgPAyBubwk1ZU8
         CyNNPFnuqTxlV408+BucvPAXibxLFRS8nVbyupbNoj0f9BM80zLqur/8nDvOPdk8
         AHAPPDyxJr091MA7cKA2u/hyCrw0TF+8XphhPQggMzzXdOs74xyYPLGHyjxbqBM8
         vOEaPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/McKO4Chc7z8wWQ8mdckPeqRCD3vbCW8
         pOGhO/O9vjzl7Ya8aSJGPTEbejwDE2c9JmwDPS9IebwN16y86M1TvAMInD1Ri2u8
         QIMwvGJpj7wf9xE8np+svLjWqrvhOee77gU1PTGf9DzZO008d8LGPPzqZbuVyQe7
         7T/NuyJ5GTyqBrM7+Tf0PPCVA7ynWoU8X2qqPJ2BbrwSowY9h9YCPX0VKD0fLSg9
         F9cbvcpQs7y+zSK8HRQ+O7NgbLvzebc8yCX1PLOK5jwgJCs9F51vPIFjZrzwCK48
         To+UPIEW2Tyt0bg8w67DvPFemrzSLSK8mh/GOqJtuj0w3FA8k0WHO3m0LzxYgyA8
         366MPAzQE73hUas8dlxdPJXdwbuFkZC6VgdYPaEOHjxE3tM7ehzdO/AgmDy1pxs8
         Z5ljPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfX3XO/QpHbwvZ5Q7uP6ZPOo3rDyFyQS9
         /sZZPaGPEzwv+gU8ejV+PGzBejxlAm887hLUPFFuAz2m1OA8KYA0vBGcYrzgP368
         p3RVvJpTk7wji7a7sZSfu4pfZDuYzfq6GiIEvMMgojzb+r+7d8LGPKBk5j3EFe09
         YaFcOTK0bTwfnbQ8TqHBPLIdWDixhxQ9uIrtO4IpGTwCyEU9+nEHPRYa/TyeSgc9
         lZv8vMs90DxG+qK8NF0OPHOjcT3n0bU8i8q3PHC77TwaSLQ8O2wCPP7NvDsQUw89
         BrG+PKiUujwmcJA8jbOsvPMfBj3k5re8KZu0OPIVJj3vuPw7QINAPGOpsjwIPr07
         8C1UO1X5kjtMkx491uDBPLm/GjuISY48MKrPPIhrqDyNDRS8n5aTPe5xLj2qqQM8
         2JInPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQzXcO4CTG7xb+ow7S5ouPeo3rDwGUwi9
         Ywc6PUNdDzxrB/Y7EnX+PNAghjyaiJ88pSEcPfUphT0TXVG8sPdVvJkHc7yfjIm8
         lIFwvHjdqrzUl1i8t4IkvE7OMrsODa+7geKeu5CNZT3b+r+7EqZuu4rL0D3l3zI+
         ETgbO4SyXDspic08josKPTZ9RzybSuM8cxchPN2BoDuICfs8A3jTPLvBxzwyC4s8
         6OCqvFQwXj1NppC8626XOyy+xT0UV008HAWaPF50zDzDLXs8hEA1PD4kiTvVRg49
         xiXMPM7HtTxi16I8sz25vBIVJj2TWHO8iESyuhKLhz3ZSFk805S+PB0OzDyRIIm7
         IznpO5dHZzsCVf08qVGuPBbkMDvlbWw8EiK6PP0Tfjy2frO7EilwPXCzDj3LeAa7
         AdfEPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgLUgLPGtkKLzzDWw79dbxPOqRCD3Jhem8
         WQYmPaD/dDyzdvw7KdkgPXTMrjxZNco8XpXbPKauUrz9zoG8nhkjvF2TGD2WFxA9
         YEYrvBFGiLxj9Ty8GzWTvE7OMruYzfq6+1A4Pahs0btZBss8EqZuu/zqZbuVyQe7
         ykf/uhgocDyHZbo8sSbZPB7ahDypqBQ9xFWFPKTtpbrZk+E84ZX0PDg5GT1nteo8
         PQkOvSAbZD1z3R68rc8KO3kG+T3NtYY8se2/PLNd2jytqOs8O1lsPBnvqju+gzU9
         mQkIPSuQEj3PBwU9VckivTPAiz2NCKS8VnbHOvR+6z2szr08ftUBPb8X+Dy6fik9
         xy8IPNxoKTwRl7g8d9HaPGAJeTw4JVI8kL5nPJYjtjwmRJy8Txz7PM5oEj0iZ9C4
         iOwVPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgsfvMvJ/WnLy2USs9u1crPOXMIT1D1gi9
         DfX0ulapwTwemCy9oc8Ru3jFKrsCZ2w8AqjzOzlHPrpfc4C8Eis2vPPCWrzGSWi8
         OWxEvFdTgrxRxVg9C90xO9I2O7zEySu8bVtSPKhs0bvb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj1eyM48incoPN9nlTy2A508/t2vPOIocLyVlBQ9smzHPIqH+DzNLyU9
         n3QjvRO3bLxNkRW8B3DPu7NgbLsR/wc9dY/YPI4yxzx4uxs9aFl4PO3jqDut3dQ8
         PiPJPArAAD13khE9/3YDvTxKsbuOn0q8X/QYPNJl8jpQ56w8JnddPJQuojzOEBc9
         SU0yPKILFDwJZK88J+2sPE/xpTvqQjw8TpRRPOt5vTzUroK8gBVVPW3/6DzD2827
         UsGePA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgLWXvO9OmHrzxA4M7o3szPeo3rDxEcAi9
         1hs7PVm4JjzAhgc89SiUPH+8djwk8FI89bsJPcsCgD0XRkO8des/vCADbLwRJIi8
         DnBjvHBpq7xpF028SBo7vHi9wrp0wG27FIqEu2fNbT3b+r+7EqZuu4rL0D3l3zI+
         ETgbO12dSTvJ+cw8tbDxPKH1pTzlngE9EkiBPCEKo7uJvpw8Kka8PP8w4zzg47Y8
         dG/yvHUAhj1xlbW8D4vWugYarD0kQNo7/cy1PKqMqzzIGwQ95NJ6PCkuoDsD2iM9
         6ZD2PAoX+zztJ+A8M0MvvbpMoz0lQtq8rjxEu69t1T2vPrM8ZSQHPbal5Txj7w89
         eDdIPMD4uDs5BJQ8jKbIPIZchDrw2so8CnQjPW0KWjyI8pQ6fePkPBobwDyrqUS6
         ajR9PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgcXMYPPBdM7xmX207G0lkPWgvFT0ARNo7
         +mHzPKb4mDwVspE7goR4Pf4o1Dyg/So95icSPT0BJzyYO2K8xyIZvEaSILqvI+Y8
         vJUNvEipkbyUcL67saHcvM4AgzoGmcY67gU1PQdEQDx+0TA9EqZuu17OdD2VyQe7
         BArbO976vztNaqi8i7UBPSURxzyl6rM8UJWsPAbAyrvfupM9StMXPTbyPj2TQhA9
         nH7avKTfZz0qPiE80c21u7NgbLuoE1U8tTgiPL9kET235Cw9homBPNuRoDvZAuE8
         q0TdPJnt6jxMWNE85GcJvXaLfT3vB5O8heRYu+faNz3HIpU8IbakPIE3wjwsUuw7
         qgm4PPWOgrxtQj89WOEVPfhyCrwQmwI9EvsTPaPLmjxEdog7mlmxPdbDKD2rqUS6
         aNiuvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgvibQu0iei7vbiiM8fQnBPOVyxTyR9Pe8
         CT6BPCXNHrxqqTC6qvQLPY4GjjwtRr89YHrCPFAZvzzeOD28IY4ovNYnY7zNaoO8
         Cf1hvF6Xc7zUutE8nXAUvVafwztszoo8DC56PQdEQDzXptE7d8LGPPzqZbuVyQe7
         /PJ6PKv+VDwv7bU8DVW5PNn0xLuFQYw8OjcEvBDvErwsBoM8uXBmPBmCmDwyC4s8
         qumPvDes4TuhwWW8/FRIO7NgbLv3wxo8K5QsPA6CUjw8mZw8yabLu50EF7x+erc7
         KtkIPBqi0jvwvRA7QifIu6Ptt7uXDXC76KfYufz3STusT5E6IjgeOc9Z9ztcm1c8
         SMfoux8xH7yOd0A8uPVSPE/xpTuAGhs6xAjoPPlcYLsb5ZK7SR3NPPeYqjxasZw7
         MgbgPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgitr5O2W6Irz/rYI7mdckPfQNQTymxZ68
         0DMrPUSSSTwbpO47ffgUPXq36jyN6L88inAfPX4vTrxGfYu8kLPBu3ofFLx5Q3m8
         xbscvCLBVby9unA9/9qYvI7nmjvp/6E7mIPPOrhNXT1ZBss8EqZuu3Myuz2VyQe7
         fZdXPKh4IbhyPJc8y2IOPR7ahDy5/mU8BhZAPN0JOzvsg0s9re8KPdJI2TwfwN48
         mcgVvTW6arxwHtG8EkkUu0z/Vz1w1tU8O9saPQAkCT3vN4o8tHhePPJXsTvuAZ49
         rEsmPeofAD15kw49lygIvfzWl7zXxna8h7AguhKLhz0sdAk9z/caPSsdJz3ddb48
         cEwJPOuy6ztzMak9+fg9PTZM3TtTTtM8DDvIOrYAQzz+PVK64fJ8PZ9uxTyFPxS8
         FqUMPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgmZptPCEIcDx0fOW8df4MvMArILyiwBk8
         B1ALPJ0V9rxZVC09Zw0svB3nHbxdyUO8et05vA5TNrzKpP67bN+kOaE3xTzPqJY8
         TN/COs3DGbyR4ja8G0JQPEpG/LvEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzHJy4841mIvGKDtjyKQfE7BYv9vFk3JD3Cnka8nkQQvPzaP7wxJ2C8
         7mVqPH5Ymbzw/Qk9fmymu7NgbLtlimy87um7PD59JLwRBMk8knukvG5JNjxF+Qy7
         Kz24uyAGFLxit+u6yrd+O9AGr7xSoRw9TF4QvKd6nbsnnY85wjh6PAz9vrtY9cw8
         S7JwvM8K1jvvcis8h0oeOwiL3buzq4A81BCYO1NssrwCeso8sjHzu0O1GTrBXYc7
         FwnpPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgBhTCO/dIHLzK8KQ7df4MvMArILyiwBk8
         LuxAPWV27TvOfrk7wukhvNrrN7zWmCi89ifwu7o+frtqqL+7XV5UuvmhxLtUnvC7
         KbWiO52UzDy+ktE6wl4uPPAegrvhOee7Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GrwPEiK8CpP4u2KDtjzSizs9iT8nPBEZ9Tufej48/AiJPJV4TzziXUY8
         dM3XvDaYdrxwYYu8myucuxuVrzwxXHA8MrF+PNS2cTyOJRs9Jb+BPNRVTjvv18o8
         lbykPCxowjxQfZg8lr32vHF/kLyw9IS8kS3OuwGBHT0ylEc8RjSGPDfymDzV8x49
         tjcAPBQIETwccQQ71/RCPHOqXbtzAwU8H+E3PS0jPDzqMLQ7mFmUPKusjDzzgvi7
         gQyPOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgoBtVvMwyP7xyC8E8u1crPO/8kjyhVwa9
         h5TcO+U08jvU88S8z2YmPY7ssbpFESw9yAS3PG3odD2nFI28yw9jvL/pd7wvtIe8
         ScFpvBGknbzyrbO7sWJ7u+7aJrzEySu8XX4QPAdEQDzb+r+7EqZuu/zqZbuVyQe7
         vIKyPMl9sDzkjco8FRK/PPCVA7x4Njg8F/AGPM5p/7ypux487iIpuzYmNrs9L+E5
         Z5jxu23jCj3pSy28VrPKO7NgbLtgIyM7VVsGPPtpH7uYBTY8mc8OPMLuDL2xaRK8
         PQc7vIbVNrzIiTm8qKUHPOeD0jy9g7+7rUr1O/u5ObsM+ye8r5y7ui2serwP+aI7
         6k7fO5vCpLzMQEQ7HWf6OwwbsTzMmcw8iMhuPE1B/jtQ5gS9/r1lPEIRJ7u8rrw7
         7cZgug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgF6q7PPQSErzgjCe8df4MvMArILyiwBk8
         r08pvJdYPTyUOCI7SHN2u+SZErwlN9E7yRQLuzhCRbwiiH28AjxRvKVXYbxTfUO8
         A5+gPBH/jT2R/l66kJi+Ox9X7DvhOee7GiIEvKhs0bvb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryqUoc8uHkZO9n0xLs7jj68ZxMtPAzMWLp1jhe869whu/zaP7wxJ2C8
         7mVqPKWgC7ygRnM4/FRIO7NgbLtlimy8evwePKkD77rKQ3y8UsAoPFzuGLtr+ma8
         WaYlvFJ0fLx8gpS8WHGkPCp/j7ttuLq3P7Y+u6d6nbtqs6W8Mck7uwmTEbyOChq8
         CsYAPHTElLtXnVu8yPBHvCDfmjunNqC6EbhtvM6NTzyG7Mc6M+oSvHDzHrvGipi7
         wW6hOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAge15Yu9fpQLxcPXs8u1crPO/8kjxW7Ai9
         Fk3Nu9w//jttmzS8wZTZOUY5RbyqwR28F8E4O33RpjwnIoC8OU4+vArFYbxYCWW8
         d5xKvE0hcryZWfE86XvgO4GO07vEySu8yENMOrS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvMl9sDwwssw8P4OgO2KDtjzN0Dq80QACPOqbDLx9uAu8/qAgvDYmNrtOels7
         DxL6u9bh+DxI4JC8D4vWurNgbLsFU8Q7pq6/PN7dwrvUVj28G9PhO3/Cn7szk0O8
         S71WvIGCpbt1BGA7oRqDuz1myTx0Gk28Zfwdu6d6nbuwFgI8gIZSPCxtSbyGs0W8
         UyfvO9oqmbtCbBK8oDQRvCkeMrrVqr48crxAvDtmCDx0Bhe8EhD+u20vIrwriLi7
         0eqNPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgL0hDvGG1lzwCMRq8QPYfPWgvFT1P0t28
         qjUEOyKqEL2R3J484WAQPAuRrT3k4FU9qiWQPPsDZLzUOJq8D1Y+vEFbBrxvCT67
         nkN6PQT/uTwT9Y678H4Dvdwi6DzewDU9XX4QPCEPEz3aX405EqZuu/zqZbuVyQe7
         nEoOPVy+NzzTrWM8JblmPEkehjs95hG7E33fvF0nXzxIMSU6CB4WPCS/ITzJiBY8
         wgRrvOLUmLueVOS7oKFBPLNgbLuyhJE8I+WZufmyAzxNEza806QfvLfwmjr77xO8
         LOR5OV0cILwxfj68DNxFPF0f4ju7RKK8L0OAPKd6nbuXhxy8i8QQO8XgZrqRlQq8
         u5VRO0nSebuTotG7KPc2uqXATDyvZpO7jGjSu/eXCb1xI1s8/OIeO9cwQzxu9Xg8
         uXiJOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg4lYBvJvK5Dud/yO69dbxPOVyxTzJ9wC9
         /V1OuuGikbxkUPU70hQFPJ8Ypj06m049IyF1PJefCrz9l5q8WulpvJ43bLzHT4i8
         QF0UvMJhrTwvAzk9of1cvKvyfrkyQyU8bVtSPNKf0zzb+r+7EqZuu/zqZbuVyQe7
         fZdXPH2JGzzDOrU89msGPFNVyDsbp5C7OvCevB2G9ztu4oa5qRCuO5hoDDx2PP07
         KDlDvPVKFzzcaIu8PBWUPLNgbLvKIlA8KqR9PAAHHDvvWS+8o9T2u4+fCbjz1yq8
         0hcou10cILwxfj68DNxFPArgMzyw3qu8gl6RPKd6nbuXhxy8hWfYO8scmbsJLAu8
         yByUOR+pDLskQba7AAiLupNw8zuhEGM7B3X6u7XFGLwTlK26d7GluywSGTv+Hdc8
         5GfIOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAglACEOxHrnrs73Nw6LK4CPdro9zxq52C6
         JDthOxtDzroQxnI7P84TPGJvpDw1M/Y8PYesPNwuPzyyhIS80EAFvPy1VTxG2448
         iFL3u+msX7woiDG8YRaFvPAegrsyQyU84qCxPKhEHzxZBss8EqZuu/zqZbuVyQe7
         /dSgPGRhPjxbcaC8RuWJPKH1pTxkhbk7XW8HvPSOSzyBiag8HTbKPApRDz0kOm48
         BO9hu21vADxTSfg8k2SMPAQJEjz+D9E7U9J9PM2dsTzITj25SRyLvHCoSjwcgXo8
         Z36lPPjAozz7dR48M5Siu+Sv8jq+LsQ8zMMBPMyBNzuRgQI8fC0sPKjOmTwcabS7
         qkBlvOpVGTwE98k8PcHtPLD2mjyCUVy7aZBEO0Tie7wTBYM8W9DruwolbbuOhdi7
         XofZPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXQG3u1SxPryZhIw8ppn7PO/8kjxUMbe5
         9XL1PCMAXDxQJ9C8Ha45PduvqDyJBI49xBT1PJRPzDwqMKa837YWvPYhWryfJQy8
         LS9QPWw+hbxaZUO8KWKQvOpScDzILAk8yENMOnhGgz1ZBss8EqZuu/zqZbuVyQe7
         8IiGu9nctjvehSu8GbzvPHroZrw6Tuo81mpZPH0zBr2riN08Zd6ePOlHyTwG6648
         0NuxvFgYGz1284m82KmHu+B1kj3kAz48VNqLO+IKcjxbdg09PTFTPDA1AL2YPCM8
         nmnfO+FbejySH088X0xrvHlqnjzE5oM5gNwsu7Vt5D0J6dQ7htCWuwz1KrpRLMQ8
         98cQPNaUUL3Vima8K/SJvGwgJrye9ei8eAvBPH9blTzEoxu8LDhNPagoFT3pZ3k7
         TArVPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqAUbvOzv4Lswm3w8u1crPO/8kjytCwa9
         1LrVPNc8M7yvW3S8kcLSPKL9UD2g3VE9+1rKPDIMmLqoBZa8t6BWvL5mdryxwo28
         JwVHvNg8KbwoV2g9NAz2vFmFjDyh2Zg8ga0aPdKf0zzaX405EqZuu/zqZbuVyQe7
         BArbO8l9sDyYtcQ82Ta/PCtGBTwL2s08/BypvNtrDLwqRcs8QnLAPDxcCTx9eiY8
         9G5bvJVC+7sfhm+8URwEPLNgbLuCXXQ8W9BGPHxXsDxz/Lg8mioivGKng7wxYdY8
         vu98PMtIXzzz/go8iGcRvGsnMrw46Ia7V3xJPOdSijy+xw88lDZpuwpgNDyfhPY8
         0qAQO53lE71ou/u7IfElvAiL3bvnNoK8acsqPHoUK7z5cbA7cGtqPSTHHz0beJw8
         guR0PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQkjaOonh7bulks07gWJSPN+t3jxz4+28
         RIyuuMQwJjvEKhK7d5IyO+XvqjyPKFw8Ck4tPKTVIrw83oG8U3R5u4QZ/zxnWVg8
         mwDTOwLRfLyzlbS7aUlovM4AgzoGcF08EOB5PKhs0bvXptE7EqZuu1ULkDyVyQe7
         ujn5PJKA3zxOBoQ8RGYJPN9nlTydMJI61y0OvCOKqzvm6Xw85BTGPNssFj2Ho/48
         RwaYvIQIUbxHQSo8GHrMPLNgbLsqDJY8VMaOuYLqpzyOIRo8YdKFu0CVtTpVHPU8
         f3vEPGfWyjwxNqk8q5OcvFTShLw3fkQ8cAlWPJCSKbu/U6c8ZhiWPITtvzy/fok7
         sEJXvI1mxjtxp0Q9UUUXPTu7nTxhUKu4GSvHOoeLKDoqNZC7dgG7u/srjLstN4O7
         EcP1Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgUDHnOkAeM7zSRCU89dbxPOXMIT1tIAe9
         OraZPKu5QTzuKim8G2x7Pa9X2TtBsSw9pwUMPVjG0TrDQ6W8bHIsvCoqd7xO4oS8
         7sJxvMaoorxw23I9Eq4wvQX3Wzy9LNo7336SPZGK/DtZBss8EqZuuzGcST2VyQe7
         /dSgPOtIlDwhOME8i7UBPaH1pTwQDJk844ZfPC0EEToJ8XE9+BUlPTYjQz23Hzc9
         aMYHvUdsUTtfoIa8+MztPNkSCz0m2J88pVy7PGcQED2q0GA8UwydukMjAjz+E4A9
         VLwcPXZcRz3AciE92nr3vPFS87kaSn+86uD6PL0pWz0bIrQ8qDmxPC3KFj1pUQA8
         taA0vHRUTDyzrFs9YMgGPW6vAD3vKDs8QlJvPMdiGTxIENK5dEv8PNK92jxyXJc7
         QRqaPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgi1bROyrKG7wSxpY7QxToPOVyxTz+mwi9
         D4IaPX0JADxKlK075tdpPLy18jth0E87DgPdPORuZryBt4y8+p9EvC0eY7wcYoK8
         uI5kvIPfRrxb6449Y1vju47nmjvhOee77jq5u3GPAj3b+r+7EqZuu7f9+z3EFe09
         ykf/uruLJTwkI8084hOYPPbMRbxuNCE91FBEPGUZdjzqqjY8CaTOPPMrBj2eSgc9
         BI65vKkvk7wmVaU5N9MzO3OjcT2XSUo8XKpyPPy3pDxuNiA9JSRMPLItE7welvk7
         PydqPLEesjxKJec8ISmdvMxfirwY9K47UqCRO1DHbj0xzJ08/wCzOm+d9Tt+LOo8
         XvItPOzTnrw29YU7yRgTPFksrzlMTcQ6s5kkPfVkJTzvX6Y7AlZ/PEHRwTwJ+Fg8
         JP6cOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgSKXVO8UCILwYCJw7/Fw4PeXMIT1St8e7
         Sb4GPdPDGTxUTIA7in6qPGNOaDz4jPg7ygH5PDdhUbweVqW81rHSu234RLvqd985
         sYiou8hLg7yYWTE9vFdXvPAegrtL0lC5BkNZutKf0zzb+r+7d8LGPHMyuz3l3zI+
         XPgfPWAxJjymv9a7X6mlPPCVA7y5aSA92RoOPB+uuDu+/wo8VFahPHYWvTz0Nh09
         sQSivMe2cbzAIKI8L4E8PHOjcT1BU/M8ecAIPFL+WTxPDyE9ltdfPL/S/zvVUq88
         K1DhPN57Dj2e3Cw9EdgOvRLsrbyUZN86nVAEPMeejz3mrf08zsuXPEQhtjxnDBA9
         DTz4O00GCjwlk4Q6qySMPAAZBbuvPPg6RyEdPSL0Hjw4xYQ7DoooOzSDPzyQtt65
         +FJuug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7GXKO42zGbw1Tpg7u1crPN+t3jw1BQi9
         uCkBPaAc8Tt01Hs7siNgPY15ODz8iTk8KgEBPfzzeryXJZa8BiCWu6pV0j31K368
         u4NcvNcboLzjK1O8bwQhu3i9wrpbsw+8GiIEvFhOPD3b+r+7EqZuu/zqZbuVyQe7
         BlOUOzOOAj0Uas08K+cBPUkehjtfsaE8mNnrO6BtRztMRgI9BWWiPCS/ITyWT1Y8
         +AqnvPD28js+R3u8D4vWurNgbLuWtS08DaeOPHCymDwTzx48Q+sMPN2FhzvHfc48
         LHmGPLrGfDwnK0o8+DlSvJZqojxs59m7Ym5XuqP6YbqN/4o7RWZyPCuxhDz32o+8
         T7VhO1FURjqcqaC6agmKO1WXILzqmB88lNktPQLbITzBJ7I7tFwvPFZxmzwQeoQ8
         QPrCOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgOPugPOZFIrwx+9C7df4MvMArILyiwBk8
         S7qau3VJRjxfmsY7K9IKvDS5P7xrKzS8vKhnu16jEj0X/AQ8rzJQvEOeaby054S8
         EmlIvCILh7xhdAw76XvgO3i9wrqYzfq6GiIEvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         8IiGuxS8GrzIjaY8DOIGu1NVyDsPsAa7UKphPKb8eDvRxNA8g5JpPKTYrTyjgR48
         or8AvCDSIT3n0RW82pvsOhuVrzyR3v87/kB+PNh5hDxZzyc83R8UPKRFwDsqlr48
         kDlyPKC0NTwiFgE8RbdavMUntjwXoFs7JwkYu/z3STsF7JI7IR2WPDeWeTzlW1+8
         Z+qEO69OVzsnlA070D/HOw/8D7xZLhg8BPWqu7DFRDyuXJ06gmbPPA56KTxkzBu7
         OIbOPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCajvvI7gm7yftTk9df4MvMArILyiwBk8
         w4EOvKV7jzwA9Qy97OQtvIGuMrwsbim8kQcYvBYj8LqFP8C7mJ9FvNU0F7xHbRS8
         v6o/vM8T6bvV5BU9aXsMPLaST7zEySu8yENMOrS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grxc1ME88wWquiURxzzIzF07X/u6PFlPr7w3RxI9j8eZPF61xDzjPxM9
         YNYmvQU6Q7vWd7y84RwgvLNgbLt9x9w8JGYnPZsipTyIUgA9+nuZPIFwBrtJBgw9
         C/SNPOj2qjyyGew8biHgvD2vhLuyYam8NFBuu6d6nbsVFoc864uIPF7yhjxrGvk6
         1U3BPKSBoLxjeSI9iRG6PD4OG7yq3Sw9XTstO0tYuDwr8Ke8vksYPReElzyQPSy8
         SOwTPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgRyzkO0U/HbzmrYk7klHePN+t3jwclgi9
         zltoPT8hGjxpViI8qgTLPPy6cTzn0O47Yu8PPVDecLz1wJa8yjShPfc6Iz2fyYe8
         iSxivF9Aqrye/1K8Y1vju84Agzp0wG27vqYrvDGf9Dzb+r+7EqZuu/zqZbt9RPA+
         +ovnPA5PTjzdqM480V3HPHroZryaRHE9bxEhPPTZKjyBcp48dqjbPEdUzDx5AJc8
         /S36vEnjWLzo2qi8k2SMPMFBVj4jwqI8JpqZPFs6nTxsIk49k8liPBCeejsxsK48
         OD+7PLs6tjzYEas8pir3vNLJibxCWfK8zLlqOzJjBD6poY88W4KTPGexnzyamkg9
         i+4HPOgGPDxXlBs8GlCSPAc60jtkywU8BGF9Pcw7FTynfQA8/qknu/fetTszo7e6
         yMC+uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfdTiO92QH7xlwY87QxToPN+t3jxvgAi9
         EkVcPTJzJzz6xAw8bMa8PGY+TDzTfj48ig4DPck7d7wX2pq8m5I/vFGmYLxTIoq8
         h/ZUvFlTirxp15g9LKfuu47nmjvhOee77jq5uzGf9Dzb+r+7EqZuu4rL0D3EFe09
         BArbO4ipQjyka808F0+8PHOxJLxHF2w9vAAdPDI5IDzTdBk8YfmWPF9pkjxVcy48
         PnuLvEh4TLxpNIq8OfTUO8FBVj6v44I8njcMPH9RdTwhFlc9El0kPK2Kgjmc54I8
         0CmkPEyYlTxMGow8L0bjvB4ocbyX1cO8NpfROyCV9D3pTGs8dN9pPMAwcDxR9kQ9
         98cQPHYKPzzN9Jc8EG7qPFLShDyZ9co8TfxnPcdiGTz7ieU7vatCO9SGVjz6HzG7
         N1mtOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfeb5O93aXLx8Bv479dbxPOXMIT2D0Ai9
         +tRBPD4MyDw2XgG8twVmPb66yDxLzYE9RgrsPMcDeLz/W6e8auplvB6efLwNJoy8
         Os5nvCdphbx68qA9YRaFvPjvEjsqplM7k6odPCfGkz3b+r+7EqZuu/zqZbuVyQe7
         7T/Nu+tIlDxuItA8mJD4PLIdWDg9dcM8UUeePC51x7v46AA9VQvPPKTYrTzZytI8
         +u40vS5ToLyNj7u8JVBmu7NgbLs2bgU97MMFPYIcyTxzDDE9EZuLPF3xlDvx/sg8
         NZm5PM5OpTyJWqc8dFL1vAEOmbxdSuO81de3OqM48rrGq2g8tMCMPC0LrTx/hRc8
         Bum9PCQMYLx5+ss8Ae+iPD4OG7wmSx09HPk5PRxOUzxRnOk7ec0HPXw9Bj3wTF48
         n0INPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgeymovCoeULxb+f48L8zKPGJqLj2Y+we9
         z+0ZPJ7QJzwJkhO9Q8wXPXLCWDxBrGY9uFjJPJd+e7xz2aW8Hy5ovENle7w044O8
         EnwfPoSHgbxTHla8euCqu4pfZDsODa+7mUKdOzGf9Dzb+r+7EqZuu/zqZbuVyQe7
         dfsJvI2jxDxB18086O3WPOd+DL04y347suoWPBC97Ly0Elg8fz/wO03WmztbjBI8
         NUG6vESwODyXDZq8nbNYPLNgbLudLLM8PDNEPKAP1Du7JC88OcVMPHgFPb1HjeW7
         V6UpvHm7BLwl+bq7T0ggO8jJszwnWXy86j7VO6d6nbsNN5c6mkmBuzvpibyzeco7
         N1ghPCS5AL16wJg8RIx9PK0VvDu/egU9+SK7OR4REDxJ/rq87iwFPNoEwjqPIp88
         W27/Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgcT6ZuzebL7wAPHw8df4MvMArILyiwBk8
         R9wvPRp2oDswvMG83jUPO5yEJ7zt1aE8l7J1PCsNgbxLcJ+8fTm/u84jfj2yP708
         AvtEvJ33qrwam1m8TY4KvSGbRzzZpBI9rSBjPahs0bvb+r+7EqZuu/zqZbuVyQe7
         BArbOxS8Grynmr08W2eRPFNVyDvWHCY9hNaSO470Gr0/6Si8ndXBu/zaP7wxJ2C8
         7mVqPNTITryIgiI86tF6u7NgbLtlimy8/uoWuQkZz7vEVyY9KZ+bO9iZNr08dpO8
         AAFvvFJ0fLx8gpS8WHGkPAkdZrwIois8i1EWvKd6nbtqs6W8er1bvNW9lrxJyPQ8
         rSaKO/GLIr3gPYG8FzGMvD4OG7xYjru80hkqPWZxbDuYIRi9Q8JgvAyCSrwSlRG8
         xv/yuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVNKAPKrFEbwZcoW7df4MvMArILyiwBk8
         hRAavECeIzycdBM6P3nWu0/iELxNMkc8S6enu0AivTrYYwS884j5u3KISbzYOma8
         AjRNvGS617vShBw9b2mRO0pG/LsODa+7pnIcO6hs0bvb+r+7EqZuu/zqZbuVyQe7
         8IiGuxS8GrxKtaA8seuYu4zOBzuBPTq8B4UvPIlX/7pcni68BsMPvPzaP7wxJ2C8
         7mVqPH36srqGt3q8/FRIO7NgbLtlimy8jTWNPElUBrwLxT68GKMfPIgn6LvPMXS8
         QsEcvOykWbxqtGu8qmlVPBYzDrw2g7m8MNqaPKd6nbsI3l28e7mBPN29R7z0HEq8
         D2kWPI4/iLoqfAi81OoVu5BTCjxQLaU8UeoivKq5GDw7iPS7se8vvH+z8ru99mg8
         J/pLPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg3RcVPUma0rs0Z8i8df4MvMArILyiwBk8
         qy5JvAnsRTx8Ock7c4gdvJ1PNrzYNyi8kvpOvFgu07uTNaC707nZu7vQCbwIG+u6
         bHHHOfNZBz2/4A47rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrynRKm7wPgjvEkehjscCkS8Ugc/PEQNv7ddqyi8mkMAvPzaP7wxJ2C8
         7mVqPHEDvLtinou8ioeturNgbLtlimy8WrF/PJw/y7uJdkK8R2grPIiW3rtFJoi8
         pspAvMZYYry593e8/0VgPHaw4rsuD6i8md2CPKd6nbtIVGO8WRKIPHMTdrxnzWG8
         LlQ6PAthdzuc+wO85WCcuyEU47vFjVQ8Y9gfvPmZDTyEjBG8tjgxvGhDw7sMy7k8
         zRCUOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg1jMju94sQLw8CG88df4MvMArILyiwBk8
         tnGfu5cn/TvcDjO8PaIzvC/OWrzsBDu8XYOlvN5gTrv7y5484sNMu+d/4LsnZX+7
         9aFRu9+pgTx+4Ky7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzUlay877movGKDtjxHrE27IiXrOzYeELwlz7Y7A7RnujYmNrtOels7
         wIzru0UKUbx7XHU8+7rWPLNgbLsFU8Q781StPIZ/bbumWQm8OtvmO2d8BLzqHT+7
         OETTuzt777vrIbu7MN6JOyayaLzSnDI81uKHPKd6nbv8P/C7lvqNPNg1FLxhEvu7
         HDruO5QF17t9P228ABKCvDITMTyNFC08zjdPOxglzDvDueK72Xg5PYmNzTy+21Q9
         6RgJPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCmzgO52NG7yvTok7uMNQPeVyxTyhpAG8
         9JErPbksDTz2Tes7U3igPPZAWDyu0oQ8FjX0PJLhl7vDJYG8kJZNvA8EPLz7rDs8
         RLCuPCEijLttvzk81lOhvIpfZDtL0lC5mUKdO4If5DzXptE7EqZuu5T9Mz7l3zI+
         ujn5PGJbLzv25WY6h2TAPLeYaDzpw/c8HcgxO1I6+TsKMwM98ef2PE0MXT2HOhk9
         /KnUvG7K0Tls+s272w34PE9VCT7EMhU8MRVYPHwgyzzpHLg8pKIbuzLiJjyv9m09
         d3MhPdnhbD0Zpi89JZELvcgWHTuzVGO8EOPZPKKokz1Qg3Y80BaZPOUBFT0PnYU7
         8jsivK1CBjweXfk8kcW/PALlYjw6HBM8YG4jPZ+VVjwBPL85hCQ2PRlTHj2UMzY9
         2B3VPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgHz6UuUHh5LodYwk7VXmGPOo3rDwMGpi8
         lSn0O4wjZLwPHgM8q/ctPewgJz0MBZY8E/3pPNCKjDseNag8bMOUOmEtabzVrHq8
         lPimu7coPTtXv9Q71lOhvC8Pqzx1BtE8fyNRO/lOGz0j0pg8EqZuu/zqZbuVyQe7
         YaFcOR2KiTyOeiY8I8vuPLeYaDwt36M8t2MTu4A/MTsSg/g8yg8EPa4TCD2U1cY8
         wo70vJ/AHrwMZRu78BRoPJ2ZeDzkhLU8/FcbPLCT/jwZDpA8DxBDuwGmFrxmO4A8
         1wKKPNyy2zwWFIE8CVoSvD3pjby2u3U80FopPFFyvzsEpSs895ScO/niXzzVSAQ9
         O2F0O0A+vbybNeW7IT5ju9l40rtim6O7SzcUPFZ7CLyc7gs844gBPVzaDD19xvE8
         TtoCOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVyokO3XPVbxNpz88SYuKPeXMIT1HsAi9
         GshpPMVIpDw732m8aJR+PaP+hTydRlM9Fo0qPYUOALww+am87eZqvHkggLw6ZY+8
         FahzvBE2sbyuEZk9OzUovc4AgzqYzfq6q+TDPahEHzzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu8PVjTtcctE8ZJgaPaH1pTznVCM9YzlUPIbt5zp7GAo9vcMLPfeHjj2hD0k9
         vSArvUw2Izy377W8joi6POB1kj2DDEg8avLaPGiB7TxHOBc9Ryc2PFFDzTuHLWg9
         gRolPXw3mT1UsG49XaokvT9PDjxKQ0O8z80QPeJj7z1Fl5s8qwbNPPWFDj2NWhw9
         uyskPPmC9DvlsT484CTrPG7oDz0z+dY81DsIPfcoKjz8Q+s6jZDXPCVD0TxKz4U8
         rCSKPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+3YGu7lnHLyS5EI8df4MvMArILyiwBk8
         5fIqOhf/gztbQxC8agMwvA2sRrwmhDu8b4OBvGMUJbzOLXc7oGYbPMaDwDvwll08
         h5h1OkQcVrtlJSi8rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Gry0uKK53xGBvCURxzwg4YQ6Nvg6O+qb2bvYh2K8LINuvPzaP7wxJ2C8
         7mVqPMrpiryB+cg8OOMMvLNgbLtlimy8ZX5VPC/LZLyLuKk656t2uymuNjsAPIE8
         S8iAPPHhFz1Kznw8lB2BO661orz1t8I8eaNePCRLazwsH506F8kcPKP9ajwfv7I7
         bB+0u7mWADyyV3o86EqZPLD2mjxmEz084T0RugdWmDvGQCa8IiyBvE3csryQPSy8
         acbfug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgELzavEwEULxzMRU9df4MvMArILyiwBk8
         nezUPBpTNzzxUIC9VtE3vIMCQbzwhS+8KieMvMCBnbscVBE8Gh9WPFLflblJ8FO5
         JarEu0j1DjvJuJ27rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzHynu8y+ujvIlU57zChIY8OakLPPKjSb23+w48xBwWOjYmNruDsxs7
         SSx0vDHXO7wzzn28ueqRu7NgbLvRulE8P/X4Om07aLurE208PjNZO6UJqbxyH+47
         8MDuug7LGrvTkAI6zTKru6BOoTtWJHS8XyEavKd6nbvE2FY7Qcpsus8iSLvxMdc7
         3VfQO1LdAb3TSYg8oG7uOyeFFbxxS4U8su8UPQC1GjyoWrW8Lr+vPLO0UTyBPcg6
         5ZMOOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgeAfWO/5OGrz6mI87gWJSPO/8kjzt4Ai9
         B6xpPYPG+Dsqnhw8gMCZPBVG/zqDlKw78OvRPA00dz3Kx5K8VX5LvOsUR7z8X2S8
         ClM9vJl9m7wAPUu8bjpAus4AgzoODa+7Kv9FvIIf5Dzb+r+7EqZuu17OdD3EFe09
         ykf/uutIlDwlEs486u2HPESrtbymKV49TWYoPPaF9zpeI+Q8T43KPBu+hzwfwN48
         FVABvVxLKz0EOc46nUw9uyy+xT2J99Y8pMyrPD1qqzz8nx89dmiBPDINxrwZkKc8
         kIRNPN9ilDzJQaQ8cpqavJyR4Dz0isw7+M4qOBFRPj2ahEA8i4TwuXOitzshP+Y8
         XvItPHs8Jb0s1PY7ACkHu/hyCrzI1Ry80DBhPVnDRTzxXQk8JP4DPYkuAT2dz4E8
         tPAmPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVk30Ow82FrxMw1k7EaVVPdro9zzNkbu8
         EGADPUeZBDwT7e07fj6dPcFnNT1yEL08w9w5PSbXZjxICa28TkFTvLs7fLwKeYq8
         bfjYuybThj03kau7WL66vEuzljx0wG272bNsPDCORD3b+r+7EqZuu17OdD2VyQe7
         /PJ6PCSvljt5Y0g8tQIfPXroZrwC9sc8rkrDO2H0tDs4Mz09vYrWPGAtozyZ7qo8
         /8DEvD8UALt//E+8h1hxO7NgbLu+8Vc86NiGPJTnyTzUaZ48RcDzO4UF0jvgZ9U8
         KVhwPI2gRjySH088xR2AvBbFBzyZGhi81JH0uqd6nbtgCq070NtgPMprgjy+wvy7
         GBV/utmgrTsSzNE8Ilx2PLhhMbsm3K8895VGPQGsTzwjveE7+4gbPUYTyzxQFGQ7
         A6BtOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgHgShPCJNHbx8p9u7df4MvMArILyiwBk8
         pDTeu9xwPjzgC6Q7/hdmu7gnNbx7ZA289eLGu0P7vzy6iDy8Vi8+vJpBbrztYom8
         rlpavFkvT7yaC9M8yDNhPLaST7xbsw+8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzU3Z88c9ibuGKDtjyOv7Y7guxYPOF95DtOzBI9XjAePJJFtzvmljs7
         IsP0u3QaujtJKsO8ueqRu7NgbLt3uBC7bQTyPOzvUDynJYw8WKJtPP5JBjzOSlQ8
         SO+pOzrlqLpD6F27DGe4uk1lODviSu68Oo2hu6d6nbvI3a67OmalPC+a6zv1Yug7
         c41LPHSGFjxw6e88qH+vPE/xpTtaAwo982I/O8nMYDxJo4s78awsPTUl4TvePhy8
         epPWPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgu7DHO/huHLylbqA7df4MvMArILyiwBk8
         MIpFPbR99TueUsw7w6cgvK0aPrzqgSq8jVQHvMR1rLp9bZY8+R+4O3VwHDsVEmG7
         qVQ+OpiNH7wHF8m7+hIjPKvyfrnhOee7Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwEdxu8Ar/Uu0SrtbzB70U9cX4NPJfltDsn96o6FVNeOy41qbo9L+E5
         RoT7u/2UOLytAy+8xZSaOrNgbLvjeIM7soSzOorjNjtPCSI9U4Q+PPiS87xjP3O7
         I8B7u+lMurr64Sm7lQ0HuwO+P7x1qF+8bdQnulA35jt/vZe7bcZ3vA+QKbz3Ky89
         KzXtO/ZSHDzeymO8L072uw/8D7zDiTe8m686PW6VGDzvFIy7MRPtO6kAADyIWMc7
         L062uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgE6LAO/NMGrxk+KE7df4MvMArILyiwBk8
         L3xDPSjW1jt6/Mg7a6gavLQ8L7wvPim8drLZu6B3/ruIfwM80UDuO60ljTzmpAm7
         zyAnOhgYELy+NMq7MscXPIGO07uYzfq69NI4vLS1CbzaX405EqZuu/zqZbuVyQe7
         8IiGuxS8GryoNZK7Y8fDu4Idpbwsej89/1oUPI81ADvXmQM81kXiOwlngDtDkp07
         QAv6u4KuPLzef0K8VrPKO7NgbLvDVuC6O3rVuvX5ZDsdHCA9Urs5PKqVA700laG7
         7wG1u1j8VruriIG7x368uqS+Qrxdb1i89IUZu6d6nbtIELa7RF2JvMsrR7zU8So9
         p136O3i4Fzx4FMS787uzunOqXbtI51q7nQc2PdecGjz3HRC85w3+O2snLjyNB5I7
         Pf5rug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZ08TPevL3rtMGsK8df4MvMArILyiwBk8
         JVY7vNT4UzxPaPM7QOD0u1tuQLxxTc27yA6AuwljTryJZd+7swDQPNmsfDwRj947
         iqQKujVhVbt5jDC8TiESPIpfZDtbsw+8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GrxRRbE7XGIVu7IdWDgZfj68BiRMPCrXHTswox68kwpau/zaP7wxJ2C8
         7mVqPH95g7xsDVw7nUw9u7NgbLtlimy8p2u0OwhusbrscWe8qXJBPDj6j7oCRFW8
         ePewu1J0fLx8gpS8WHGkPHj/Brx/J2e8qxzAO6d6nbtqs6W8pWGVO9n1m7t8Cwu8
         4lLbO0ZclLtDdAi8ntPNu5Nw8zvZyEs8+7GFvE9zUDxNu2Q6iRgUvNJ1ATon2e27
         T6BnvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg8LIdPBcrhLr1Aey7df4MvMArILyiwBk8
         FhElu/xfeLsy5Cg8WcnBu7A3QTyGCbK7UKZMu3j+bbuOsyK8n41uu8T2JDxSwIU8
         wg8hOjefZbz8Zo+66XvgO3i9wrpbsw+8h3oevLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         gOAQPBS8GrxPnqe873TgOt9nlTyVQtu7VguOO4HIpbvsXS68T+krvPzaP7wxJ2C8
         7mVqPCDOEzuEv5+7dCJjOrNgbLtlimy8dYERPNNvH7wk9wO8jgXbO5T9+btZbtK7
         0wmVuw6ev7vVR8a7XuiFO8RSBLnSZmA8ogyHPJCSKbvb9gy8YsgvPI0Q17tFkQq8
         JUe3O1hek7tuajO8v8zsu5jfszzOhr061gMvux9x2jvK3x+8DD0RO8Pccbu3wE47
         /8MqPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgEPBNPLNTJDwOtK+8df4MvMArILyiwBk8
         H54kOy8Mn7yVWeo8RQAgvBxbTbyAvjm8ocEwvCj/u7sMfh08tLu/Om0prztDPKq7
         cdSeOyDi4TqoilS7G0JQPEpG/LvEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwaR5W8AZMavEri97wrSZM6FtGzvLEd/jwWSkm8QwhSvPzaP7wxJ2C8
         7mVqPNigMryPeJk7w10qvLNgbLtlimy8i2FYvPXEE7wzfwO8+wWqvCti3TyZVka8
         VEASvFJ0fLx8gpS8WHGkPHMlBbwNZPi7MfA2vKd6nbtqs6W8BwKQvEhoFLsP5J27
         VxaTvJdEzDweLuu74Lkpu5vAErx/ERi7xioWu4JMnrxpw8E8xAw+vD+3VryQPSy8
         nDakvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAglYDeOxHiHryUBpI76BQbPWJqLj2OWwi9
         A3UpPR2VGTykzMw7QWqlPHoMvzyNxW87/5kOPfq/gLxgt6i8pIRjvBCsdryJ7oa8
         JWsgPrdIfbzaaVi8QkUIvKvyfrlbsw+89NI4vIAOND3b+r+7EqZuu1yZpT3EFe09
         +ovnPM21bjy3jM48c03FPIIdpbxahjk9wgIXPEzm5zv0juY7upGRPDHjkDwMBJM8
         cOS1vPSPnzuwUJ682x8tPNkSCz39qoo8ZYFyPBBBPDxcuS497WpkPFxTqTq1+O08
         oSHWPNQD9zwgGN88nqAPvXd6FD1dtvu8wBaWOxzHBT2TiZI8dwTQPG7ytTw0IB89
         CT72O/7TEDyuHRK8ohTIOsQLkLtJ6so7HJ8/PbmRFzzvUKU7FHJ0OssBAzzyxQ47
         07XuuQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAghYLeO6W4H7xlzJM7BjyQPN+t3jx1mQe9
         MRc1PbsmIDw6Yto7tGDnPFxrIDxns4A7kyL+PIYye7wlt6i8bWRgvBdwcLzwPsE9
         Kl4zvB8qoLxlnFO83mwKu+7aJrzhOee7vqYrvDCORD3b+r+7EqZuu69v5jyVyQe7
         fZdXPHbMqDyALM48DRS9PI8NAbv9VkM9uPocPGqO+juwrl08s/hxPMKPyTujgR48
         gVGYvFsyfrzbC4w9Z5l7O7NgbLtbUh48/QXVOwr5LjyIqiU919J+POSKsTvs7ag8
         RRyCPDqBPjz7K2U8YiXUvN9R3zwq0Oo8TIvbOqWupLok/Zw8GJTTO7/nWDyhVig9
         lLr2O2XXFzz+bNq7zigVu9l40ruHpXu8uC1OPf06CzwbMK07EMZNvDpC9buFPxS8
         aPqIvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgq5DeO8qjtbvlPD84GoStPNro9zz7bnm8
         aXVOO3IMNzqWQYY7DTWUPfaYxDwThFo8hMMPPW3bZLz27qu8Y1ZVvAMffLwhCog8
         BLvKPWDwhbx1QzO8JusNvKvyfrkyQyU8yOvtu2fNbT3b+r+7EqZuu/zqZbuVyQe7
         ETgbO5hPnTwH7MA8m0ELPbIdWDhi4j08JtLVOq+92zt7cec8LmSYPLuF2DwG6648
         l0qwvKJ3LLwpnqA8K6VqPLNgbLvNfq08kr7KPFgImjypxEY89GSZO2ADBTwKSBM9
         k5q0PP+qLT33Y/U8NffGvFOd6rqFoy46b2S7PKcpLj3CzzE8N+KQPATxozzNAXm8
         c8ixuwVTxjvTXmO8/hZHvD4OG7z6EJu63N0oPcR2Pzw5ueo7rLtiPOjn/jxw2mQ9
         fX7jPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVO7iOx7KH7y5JJA76BQbPWgvFT3VEJq7
         LlI9PQouKDz+BOw7hBMFPWAjlTyQdHY8ut0YPd3vWjqjGZi8zeo/vAc8PLx+i1A9
         eQmku2iXdbw5DLq72LFRvIGO07t0wG277jq5uzCORD3aX405EqZuu/KXEz6VyQe7
         ujn5PCtsQDzuZlu7TSTfPEkehjv4hxo9E+99PE25XTvMqyA9Kf4TPaymFD12Qw89
         xQugvBIzOjy5l3U9wPf9OwQJEjz3W3Q8jisHPFZy/DxQizQ916pgPFvC4Tu61Z08
         pHbNPCuU0Dy+huY8bGEDvayORD2m1cs5dr2/O+dSijzozpo8CsHAPFJrrDzl9RE8
         UCurPBviNrxhTwY97m8DPQ/8D7wBZ/g8mBNZPadJHDx2fMY73Hf+O+JZeDzpZ3k7
         EUzEOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgk7IlOzzmOrwmwyI8RDmDPeXMIT0bTwi9
         GDyoPNsobzxdnie8ilJiPdOxdzzLtzs9rOAIPa9ci7sGg6u8nmhXvJ6TgLwNs428
         sRdovLebnLww2Ys9zfvWvHi9wrqYzfq6kopcPU452jrb+r+7EqZuuzGcST1212g9
         fZdXPMAHpDv+qM88xsvtPKH1pTwv7N08PqJwPK/2q7tsNGg9/PoDPUxuZT1FCk89
         WZtQvYA06TmK4NW8L4E8PCVbPj2lPpU8tfIjPYSF4Dxhvvw8lo57PBfQFjvB4zw9
         KcodPdKihT07soE9p0hyveY4QzwtauC8NKSdPD1Gtj2sDB49rlslPc4mCD0RmPQ8
         b5Q4PAncnTvqIuc8S0bpPJjfszwb5cY83n78PGAgZDzgf/i5eS5dPR/aDj25yr08
         Mxh5PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgas3FO+e/HbxA2aQ74I7UPN+t3jymPQa9
         daIbPXOXAjyxo4g7eq8ZuyXQGrokhgA8bq1HPKqRCDwgUy68NRkyvBCecrwVPnO8
         GaI2vLEpMbzzths9If2Iu2dXgjxbsw+8T2NUu6hs0bvb+r+7EqZuu1yZpT2VyQe7
         /zs0PDPCWjzu77k87ZK0O6H1pTwUb808XmF+PMRhyLudoWA9YMcXPTwzmT00E0U9
         5+w/vQf9nbo3ds68EMJGPCVbPj0qaCk88fsXPVGV/jz+7N08rN5iPNWeiDtYESo9
         RzYKPUncaT2Q/lc9TghPvYdyRTylBPm8QI+JPD1Gtj1JdPk8CNMoPcGS9jzNkPI8
         Tks0PH8KkTsZv8g8+mDuPCOktjywIdA86pjvPFhZXzyZ6lG61l5FPT4lGT3Qxu08
         VCiKPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgj+FNOzDAY7u9i4E6WNIXPO/8kjxzwYC8
         VXFKO+HZg7tUapc7VxqkO/rZyTwwsyE9LcFEPDDcbrzJNq28LS3Gu2nvQTz3SW08
         n4Q7vCZLkbzGWuM8LMBAvI7nmjsqplM7xgqrPLgGt7nZO008EqZuu/zqZbuVyQe7
         ETgbO1BqwTzUUeu7BMiDPKH1pTyAUqE7BmRqOljmjbrTSjo8181sPC179TzWK348
         n0W6OdCvlrzPUqs8TEAyPLNgbLvXoyA8GoUZO3QmYTxHiQo6BhMfvM3w/ztY6Pg8
         gT7aPHiYAj2b0tE8RmWevD4Cj7wxk1o6QIg9PKd6nbsKpMY8UagLO7lL2TyrT5E6
         uVi8u1KXBjxCVvI89iIYPYHkjzxyqM66V+MVuj9epDsH1im8Rm1rvPGZkbyQPSy8
         JNnFOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXgO3O4DrHbzR67E7klHePN+t3jzTcJe7
         6IICPdzC9DvwcRM7bFvCPCu9MjpnNMk7hITIPLCmPrwaDoC8CYQZudBZgj3GEwu8
         VCi4u7kOh7y1H5O7JusNvEpG/LuYzfq6T2NUu9Kf0zzXptE7EqZuuwRqHj3EFe09
         fCEXPQ5PTjyokEM8mJO4PCURxzxJvAg9FyM0PD7TUTv9ugE9LNkEPasYYD3YNxw9
         8u65vK1zjLvY0Ku8wrPfPJudPD6QOU88bUPbPFwt3Dzpxpk8uMF2PI3hFjty7EA9
         BtT3PETaXz06BTA9FfscvW899Ds9/Aa9uIRRPNKepD3zKIQ8HaAVPTgM6jzu4988
         OfVOPK2lATuLaTU9dMYiPetbXTxlcxc9kRkCPXmiFTzYeRw7KIsJPQ2aAz1U3yg9
         W0OaPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2lr1vFGjnLzljzw9df4MvMArILyiwBk8
         unTFu2JdoTwoCh+984svvFabIbz6TCu8GgmwvOj5jrtjxUo84nnAub3iLbrOgbg4
         sA5yuw6tKDyBMrq7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxSs7W8mbeMvOd+DL1raZM7EybUPCoVprzm5hM9xQaAPF61xDzDuuQ8
         W0jzvGErjrxeZY284RwgvLNgbLtgRiw8+F+PPHebhDyotQU9eg2hPDYexjqDvzc9
         MAviPIB2Dz1quxM9qt4RvcdxsrzMMk48a4AkPKd6nbsn+pk8rVGGPAvXyzynmZo7
         rAPKPPLYaLyNDiA9uXORPPhyCrwVxoU8XGWxPENgsjwEDbe720htPbp6DD3uVec7
         xmWpPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg1hnDO33EG7yQ9qI7df4MvMArILyiwBk8
         2KBOPQz95zvTFtE7hoQuvAtuLbyCsCK8kFwovJszs7vjWZY8meiyO+aKizsTv4+7
         l5azOl6YALv3jd67N5xKPIGO07vEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryCKkO85hBbvAY4BL2LH1c9xG8DPIV0/jtpcnO8TMcxvPzaP7wxJ2C8
         7mVqPBFx4rvR9TC7w10qvLNgbLtlimy8a0nBvG0tRrzEJUc9Tr9BPK5hjLsUpyk8
         IDQ3PApYKjyGWTY8/5BsvECzzTwZ2eg6UHfgO6d6nbvh7WE79lwgu9PKvDt5UzQ9
         trPlO3QKHjybYG+8NXYXvISpK7yrqMO8wG9SPQm7GjzExLw7YqdiO4K36jvzBLI7
         5djFuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgjyjHO3W5HLzNgaE7df4MvMArILyiwBk8
         n4RnPXpU+ztK7vI7LrEcvDkZMbyoby+8WQ3Ou0A5orsCmgA8408vPJGpD7kkxtU6
         U/Nlu/tE1Le9kpC7TiESPI7nmjvEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GrxfxIW81OjWu0ri97yu4Gc95ioLPMwCAzxjeq87Nm4PPMKPyTujgR48
         XgD9u6EjMbwACuk8GzXfO7NgbLvg9uC5mdOhu6KkljvhmmQ9gCg+PGSISTxbVIc8
         jCmJPOKyXzwuyYM8pCVovE8vuzzOajc7UNcrPKd6nbuKUJI7yNMBuqYBUTxZj0Y9
         8ZzwO6ZiLDzc5m68yOAOvPhyCryNkui8pgVtPU5kDjxCmMY7Ha/SOygqIjxbqBM8
         Jet9Og==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2AbDO/84Grxev587df4MvMArILyiwBk8
         yH5HPW3u1zvo/tI79NovvMYZJLwmSi68q1YWvFTmxLspgro6qteFu7Tf/Tqgp4k7
         GhKkO6VjTzxcC9m7pgQ0PPAegrtbsw+8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8Grweu2S8DTI9vMCPlLyJhUg98ssYPB4LAjyppNE74l8UPMKPyTssJXA6
         mi77uzcLQ7ws1Cq8GzXfO7NgbLtxMbq7aHcXuxWTnDtH6k89AKgrPOMtMjz+ayu7
         OuYvOxbDBbvRLUC7AdAJu61ZWbygOUG8pQS/uqd6nbsivKK7UTFpvIhPajoLFSo9
         L7cJPIhjHzwhN+47rQEdPDZM3Ttl4bu73ORDPebWGzzLSL07DubiO04CFDxB/Rg8
         naJouw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgsSjEO3R0G7zSY6E7df4MvMArILyiwBk8
         l7FHPVEV6Tusg807xnsDvIRRKrynJzW8N14/u9Etu7s/Jjs7LMyEt+D1TbsbqrG6
         4z+1PH0rzjojSpi7oS8BPHSHCjxbsw+8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxddIS8J+GXuv8BhLxKbUU9EnsXPMw/ATwkSc47nyEQPMKPyTssJXA6
         9Sv7uwyTR7xi2Qy84LbzO7NgbLtxMbq7pGsCu7kCqTulok89E+sqPKLWMTyGe3S7
         HNPQOpWlQ7vGxYK7POJruscdT7w44Uy8hg8Vu6d6nbvSL727OEuCvC63obkksSg9
         mD4LPHIvHzwS1PU7Zn8pPNsnxzuKATK7btZBPU58Gzwh3Lg7rLn9O+1DMTyqqQM8
         TPlHOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgD0nAO24BHLxp46U7df4MvMArILyiwBk8
         AKxDPSrQ6Tve7Lo7+UQqvLFDLbxdGSa8L5cMvCtPwbvD7vs4AN8kPK65hDsCYJa7
         0thSO6mHCzy5cKC7N5xKPEpG/Ltbsw+8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxDPoy8pQgmvHroZrw6aUM9Xm4ZPLM1+ju2XMI7ger4O8KPyTssJXA6
         /if7u1I4I7z/dl284LbzO7NgbLtxMbq7BeHDujb7Vzvku0I9Oz1KPNqnGjy/8bO5
         CjH0OooYcbqhFkq7N4UeurjmSbzUtS68NwiGu6d6nbt4M/C7f8tJvMlVAjtNLyc9
         ak8GPFesIDxnQAk8VZ4qPHjKBDwR5my2EqZGPaWFFzwsDrQ7XRRBO+CwuDuLGSQ7
         IgYguw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgjbjCO+3iGrxfa6E7df4MvMArILyiwBk8
         AKxDPQuA3juHLco7ABYkvP7XMLyu3ye8aIcRvC4DgLu3j9k60rY3u/6wKbsncqm7
         A30uPBiwkTyvrp27wl4uPLjWqrt0wG27Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzMf5e8scwSvNK9grvnuTk9f7guPEmnBTwLJLQ8OWylPF7xszx5AJc8
         qhqAvD+6d7xifjg8rTWZPLNgbLv2DFI7xJJVPOOTXzyfXUo9A8UtPHsFLzwvGWs6
         cszSOwNK6zrg+GQ7GFTIu6hzarxAIxY8foE5Oad6nbtyEB46ZyDIuk8hqjuK6SE9
         bvcKPEJwHDz6Tkw8yhqNPJNw8ztdzrc80Uk2PfGqMzys8L47dv26PNz61TwBzaE8
         nPdjPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAguo/BO8HPGrzKQaI7df4MvMArILyiwBk8
         8EZFPYFP3DuRIcs7kB0jvBc/MLyLFy68dB4Mus5mK7yPEBO8s2D0uyJYNT2rxvI6
         WHN5unnr67te0AC8U/ZEPEpG/LvhOee7Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxcWrQ8MdZkPLIdWDjBwEU9YOkRPNW5/zstDg48rVIxPMKPyTujgR48
         oxf9u4DLV7yer/48GzXfO7NgbLvg9uC5viCSPNx/MzyAL0s9loU1PN3TNjxC3VE8
         hvxaPGEMHTz0sEc8SHxKvOa9yTzd9ca68XDjO6d6nbsNUGg7E0FsOwrRRTw/hi89
         LA8FPFH+JjwfvDI89g8hPL5lFTzsNw27GhVGPSXxCDw3sqU7ADdsvJ/QP7z46Ra8
         03zSvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgyHDFO0WCHLyihqI7df4MvMArILyiwBk8
         om0/PdzC9DvrHbw7bSsovGQiM7xBRyq8V8bKO9kPS7w4jBq8XZGpu5hRKT3MBm48
         Y20JvJudMbyOSBK8+hIjPKvyfrlbsw+89NI4vLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzLgcg8KVZ/PLIdWDiY0jc9GYkaPPrc+TuJWn07utlKPMKPyTujgR48
         jhn9u8HIf7yfFys9CS6NO7NgbLvg9uC5dj2PPBgKMzwerB49Fx6CPBD20juM1a88
         aKuWPPwklDypU9M8Dr6yvG1eJTxi8K07UqCRO6d6nbuhVWA805huPNiCjzxpS3Q8
         wQihPMwBJTnmySM95IDfPDZM3Ts0YwY9nlBFPSi8Cjxr3qE7pDRvvMynOLz46Ra8
         6gTzvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgjdcLvP79ArnoufQ7VXmGPOqDczwhdEy7
         sG9NPLtXpbxSnWE7IpTqPBZcnD1ewJY9Xja5PNcVAryoqYC8Cs8pvPVItTwoNr87
         MhXRu4amjrvg5BE8FTt5vM4Agzpszoo8I4aDPBOhkTzXptE7EqZuu/zqZbuVyQe7
         gOAQPMQdPTxhaY28Qpa3PEkehjtnPy08gQtivLmmYLvE0Zg8Gg93PAFt0jyZ7qo8
         C9d+vEO6A7xsA6I8626XO7NgbLui4ko8kN+Pu9zETDxBkhA8PSj9u287GLyckCI8
         h5QsPHh1xTyqoZY8L2hrvDGUILxXwIQ88rozuvu5Obu1MpI8uV3KuyRoBzzFX3s8
         HmkEPJYcxbzKT0o8/FNkOyeFFbysrYq7SiJ3O4WGFb0DfZk8kO41PLUxojzApTM8
         /Ug/vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgX2AGPJq2EbxFoxw76BQbPdro9zxUIAO9
         XvRUPP5EDjwaLJI7IVr0O5Z6QjsGNx89X2rFPP/iYLzqSZ680w0zvJI9gjwSLW09
         kuTZu2dGo7zYbTm8kHKvvPAegrsyQyU84LoxPWMhgTzZO008EqZuu/zqZbuVyQe7
         dfsJvIkiEjyZ4Lw8WU2NPKH1pTyC0rc7/3nyO7lbi7rlIHU8/jejPEXc7Twm2cI8
         XC6PvFH6RTx3luM8/FRIO7NgbLsyOLg7pIHiPHGxlzw9MhQ7m5S2u2QIfDy7G4w8
         ZtPDPAL/0jxlRMg884y2vN6HuzsOI+A8dq2+O6d6nbuLaoc8MKHGPFKpuzxfsrC6
         e3SgOsbDrzt1i/M8wL7tPDH3bTz5+lo8mGzZO/dBiLwku608X4YJvG/eDjv6HzG7
         2wa9PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgAcMPO67f1jsD6xC8KcpyOv+XDjwErgi9
         NdQqvMLz7LvLBYs7g613PAhs1zvBVP87ejKiPGYYgLyn2Ii8A6eZuM6/yD0+qGG8
         R5BWvC57q7ycQVy8N7WcO4GO07sODa+7Kv9FvGMhgTzb+r+7EqZuu69v5jyVyQe7
         YaFcOTOOAj0i7s48916VPP8BhLwClRg8vihFuzk3FbtUjI88hpLxOzYmNruDsxs7
         EtaWvKymmbwfdHA7ioeturNgbLtLK3s8diCyPLmwNTycL0k8mG6iObN5obs94FQ8
         HoJxuiqm57uip4+7IIy6u4NBpbxstMY8mKPvO6d6nbuQUqs79VFcPJjkJjticD28
         fPV3vIdSSTx1RXS8bGnBvISpK7xshA+85FhEPXTpCjyeVjW8Pi4yPH4nujuaT6K6
         7BI+PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgX3hlvGp3RLwv38o8u1crPO/8kjyp/wW9
         cD8YPG/o6jsWB+K8Cgo9PdGBu7o2FCU9x5mvPDspsTso76K8j9VgvPGqdLw2uoi8
         X/1gvOwq3LuFT0g9CnjBu6vyfrkqplM72bNsPNKLujvb+r+7EqZuu/zqZbuVyQe7
         dfsJvMl9sDyD3cg8TNfBPNn0xLsnjmU86bEMPEk2AL2uroo8/ABrOy41qbq2XXs7
         cu/ru5nJg7nFR3u8jbsQvLNgbLs3bFI8JDKFPDc3hjscxqA8bHNJPDtJKL0ncps6
         cpe3u5lIgLp6Qos7V+Zeu+nAK7vVene8bMM6vKd6nbssWwU87bf+uwK6+btprZU8
         G/xZPKNyJL2o5Bc72VejuyeFFbzYiqi7Y4FEPL284zs0/tO8F5aBPMOBWDtG6wa8
         KoxjPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgIScQu6uhv7sBqwQ8df4MvMArILyiwBk8
         +UJXvL8CiDsbYl+7tCiOOSq4cDwxkn4871HaO7c+FT2sLsW7FVoNvKUSJLxp+OS7
         kcQFvKG9jLwGiqO7ZHQ1vHi9wrq9LNo7AAM4PFXeGrsj0pg8EqZuu+ub5jt212g9
         O97VPBS8GrySXF48+3JgO4zOBzsEqGC8T3AuPE8gy7pMTU27chg1PPzaP7wxJ2C8
         7mVqPC2mED2od8g7tW2GPQQJEjxlimy8gxUBPLLdATo6alq8usHMPM60Pztx3bq6
         e9qQPKVGW7xqtGu85KJaPP/cNbtMpzE9O8QVPpCSKbtvlGG8THgPO2/aq7uinle8
         J/ZfPDCPJTsqtY27cr5JPFgY8D1zWIe7qpZGvEk5rjyqXpM5YMu2u+bhZjy5Zc49
         Ea+Ouw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgYODiPKo+irw0E8G7df4MvMArILyiwBk8
         EccjvLk4rDyWv8M6UXECvJFiHDoprcO7kMQ+u5tyrbtGYrI7SLBbOxJjDDvKgGk7
         RngkPE3+Fbvn//u76VXRvD6yFz2Yzfq6vqYrvLS1CbzXptE7OvyjPa9v5jyVyQe7
         yO73PRS8GryTK4u865CAvIzOBzsN5wG8RkqwPJjckTlhwo081yxPPDYmNrssJXA6
         ofbvu9+YAT1ufUq7uFnjPQQJEjzOY0k7hH8NPHADdDs1XFI5wpUIPKnlTLXUO7s8
         dpGXPB4vUbuFTMg6CcQkvG0jfzt0MJc8xX26Pfu5ObuJCAU8Fd86PFUFJzyK9Q06
         pWaiPIWycDlLXPo8Sa2xPFgY8D1RmQ082o+ou2xOrjyfrKS7IzfEPGL9Tzwiutk9
         Q636Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgJ3zCu2n5I7xHzoA8u1crPOqRCD2F0gi9
         frZ1PLPDRzsWp32816ISPUjB3LvCLO08W0eYPBlP5zyVbJ28JBNQvMrBZ7yBV368
         07tNvKGVkLzBmto83mwKu7aST7zhOee7GM2+PKhs0bvb+r+7EqZuu/zqZbuVyQe7
         dfsJvBHDHj076888cfetPCtGBTzxYFE86D4COrT6abzmluc8cKBwPMU6QDxnteo8
         D+rfvBzpoDrXv5a8HJsLvLNgbLvcBAQ94d96POEMhTwuXKM6lJhQvHboBLsNxwM9
         /gK3PO59xDx5PN08gRPYvO5QXzuR+6+8foE5Ofu5ObsMcuA8C2NhPEBqxDzB5Fo8
         ytp3O5u+ZbwVso48AywiPPMdm7tR+kg83tshO4DLBrwFCnW7KVwaPfsk1zzGipi7
         MayLPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg09H0OpWt2Lv2XbE7VT49Pdro9zxonNq8
         hS+2PIpakbu+RFQ7bRzdPLMAZzz3nR08gqLzPJ0ZJbsWTKK82wZdvITKabznMo28
         q7v4O8tCRz1tBm08IQrGvOpScDwyQyU82bNsPPlOGz3ZO008EqZuu4rL0D2VyQe7
         gOAQPGazyDtBUIY8MBrIPLBhJjwbt0o8GlyMu5LohTveWwU98yAEPfIVMD1BrvI8
         BtrWvKxp+7vejzG8iKzoPHOjcT2eTE48PaybPLt55jwOPyo87Q5lO2Kjk7pw/ac8
         WEPNPCzd1jwX+ac8ozihvOTOXLymKtC621WkPOdSijz8BqY8lG+WO+ZCsjyZKPc8
         fTiEO6ZYh7w2J2I8kdyXPAMBJjy5cYU8ZNwhu1jGGbut8RE7A5PTPG751zzZdMQ8
         MfPmOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgukoNO41m7bseP787fQnBPOo3rDxW/s27
         L4LYu6uhgzutX1W7X/uDPKzzJjxPW4g8RWndPAw4lLp3UZy89wA/vH3eiDzP84C8
         MEk9vMlNqrxouRo9ucoOvYpfZDu9LNo7So6NPROhkTzb+r+7EqZuu/zqZbuVyQe7
         ETgbO5mQMzz+2cu7XXDFPKH1pTwUMkM7kLWyu+cD4DvQOZ880LzXPP8w4zx2Qw89
         gwj2vNyT5bsw/Fg8y6+hOwQJEjx2R/o8AzvsO0E1yzwI1zY7sdOBvBBHQTw3Db88
         MB+1PCae0zxdRPM8UHSuvKYqUbygisU8DFHyO0z0ADzxLuU85cs+POd4szwA1A68
         gWcOvJY+kTv5eDU8oL2lPK0VvDtjPkU7HS4LPLmzobzHs8E8+MHUOzx0VDyYIhG7
         G6ivPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg27iUOl6H77ucRN47u1crPOVyxTwY8Qi9
         mpW6O9X3OTr0dBa7IhTfO6MBCjySg5k8PfaDPOtLgLzHCaq8LucrvHmhmjvPKZ89
         d15NvMGBorw7QF+8LMBAvLjWqrsODa+7ZhcUPeltj7vb+r+7EqZuu/zqZbuVyQe7
         YaFcOYfn6Dzb0s482tl+PGKDtjwmHOQ7AkdUO7eNxzusXXc86cqUPHeOmzxuzs48
         OuOuvF9rBbvjrCQ9VPi3PLNgbLuCkeI8IpyWOwKvkzz09A+777y6OwiA8DuxYrc8
         PVDBPNchozx5MYI8pSFmvE4dN7t+m8s8lDwnPSUIVDyrLGk85q0ePBqshTzEM1G7
         RvCWOygnDTwa3/k8/NXjPPnlIT3Xaj+89vudPFM9CjxfL6A6fElTPHN5AjzyxQ47
         dcQEPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgP1ulvJgGTLwjZPo8Ht0+PO/8kjz2gQi9
         UeHWOd2yIDxI/9q8FI1cPXZgTzw/gYQ9UN7dPMnfdbzBqKy8Zw1qvJm1fryZ1Iu8
         ii5avKtlGT36DUQ9IMtku07OMrsqplM7h3oevJCNZT3b+r+7EqZuu/zqZbuVyQe7
         dfsJvPqOoTz/wM48RvfnPMfG1rxFLDc78PlCPA6OBr2x10I8H25CO//62bpDkp07
         nb+xvBgXTbxxDYu8w10qvLNgbLuScbs8v4KXPLDgxTsWQwq8zUwSO2TPX7xzH2y7
         4ekqvN/32rvnQ3W72fEPu10nubtrhnK8JeNLu6d6nbsb7C85YjKLO7nbHLxO8Ou7
         rMS2O3aVW7z+Xl08qQcAPISpK7zBSwI92LAQOaSTpzs4RqG8UrkVPBgZCjwbeJw8
         4bWDPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVMk0vI+3LrygaKo8acGjPN+t3jxYUAi9
         7VqmPN/2fztVMNy8cfB1PU5b5Dz+azE9wtUGPYQxgbwN3zA8u/zOPZSwTru3WDm8
         xYBsvBLhsLws1l+8PWTAvFlWAz2cWUE8GM2+PLgGt7nb+r+7EqZuu/zqZbuVyQe7
         PSePPOtIlDyKkMk8DzwMPXroZrzD7Y88r9ZfO2j7iryihQA9JD2JPMR/hjviXUY8
         lBm1vCWcmrxJJIG66tF6u7NgbLvIvYg8yN0HPRKMrDyCfCM8BNAAO8/fLLwAoSo8
         8vPdObqZhbsNkqo6Av3Bu/CqdLzb2hO7wBaWO6d6nbsD3aE745c0PM4oQDvqtjC8
         0VmduzHREDo+QBY84nsFOISpK7wREI08IgNEPfvg4ztH/zK81PkyOw84gzssQAy8
         H741PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgHW/oPK4ojLwdDsy7df4MvMArILyiwBk8
         bj0dvCYTtjw84ek60kDCu8BNBzzEobC6jdG6O2QHHLz6G9m7HdGlO1nMRDxEj1c8
         o30tO2HHqruAYM27c+kcver03Tzp/6E7kN6dPLgGt7l+0TA9EqZuu3Myuz2VyQe7
         2SfQPRS8GrwuIF+7Ya47vNK9grtMvim87mnPPCz7IjupOG66mOCAPF4KmLtm2bc6
         Vzn5u2hqfby15408ca7rPbNgbLstihs8vcT1O6Y7PTuNlzY7mBiPPMDzLTv77SA8
         SL+APLNFsTqDCKQ7ohU9vBbeYrwChzg7czdLPaP6YbqCOxA8ljiDPFFhHDyN9cs8
         I6dPPCpl0boarwi7ffE9PG0hHz0/uZQ8CbQ+vJ+OzjyXicA56OYCvAexKzzyus89
         Q8zBuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7sk/O6EPi7vVWAI7df4MvMArILyiwBk8
         emuIvIjNszsWpJ67ZfARvMHazrvIYxe82yEmvGouAjzZ+r+6MyWzu8HUBLwZa5s6
         VtkcvJPxGjvjvnQ7ehP3O7jWqruYzfq67jq5u7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxpeJS8bMANvI8NAbvrEo+8vQ15OhfwDbvHo0C82FtPvPzaP7wxJ2C8
         7mVqPDae9DoVFAK84RwgvLNgbLtlimy8CJYru50aO7wGRZ689w24u2z0djtj0JO8
         QjSivFJ0fLx8gpS8WHGkPBb5kLvFF0k7C709vKd6nbtqs6W87nPYu7OlibwDk4W8
         BJfwurhwUDtJhFG8CKpdvGwgJrzis1o8x82JvBfLdLo/FPy6OgsxvHSHUrzePhy8
         X6uHOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZ0naPAdNjrwHU5K7df4MvMArILyiwBk8
         nT4kvM2ZsDzE9L853Me3uxCF/Tsk7gS7anwTPDKEQbxHSHa7iK9pu9FOmzzP55o8
         1GwFu+l5wbswAfO7CK0YvT7hoDy9LNo7u1HmPKhs0bu/DwQ+d8LGPFULkDyVyQe7
         u0eSPRS8GryHISc6ER0ovEkehjtJhDa8uZfNPFKxEjsi5tu7RjpWPEJ987veJNG7
         0pN6OpLkZ7y9h8E8WrmwPbNgbLvg9uC5YIoDu4a7CbxdBEy8hcgAPRDdAzyS7HS7
         8SpqPGKfk7qJyVW6Wnm2u7hKPby4sw08zmyKPaP6YboVk2c603MQPJbYLruxrUK8
         mbbDPHwamTspOQK8fVJBPLWR2D1Oloq7nOMqvEKM5TzrlNY66g4ku6t2fzz2aZo9
         kmE/Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+2KNPJ4kE7ysu627df4MvMArILyiwBk8
         u3sxvKhCJTxxpe460ahZuegD7zzZ7FE8s4gwPMtJSrwcSSi8Pcr1u0usBzyl+pU7
         pzj0uqHvSbsjo4o8LzfDvE7OMrvp/6E7DRT6PNKLujuY60k9OvyjPVULkDyVyQe7
         vXMFPRS8Grxa6Vu8ZoGAO0kehjuG2U28Ek+HPBus9TnYYJm7jZNEPPzaP7wxJ2C8
         7mVqPI8Yj7z0pDc8yH1LPbNgbLtlimy8Ke2qO9OVgLuj1Vq8FED/PPUX2Dvymcm7
         OYd6PCrZEbxUIBG8GBboO0Kwjrz5dKg8UhygPaF+wbn/LhK8xU+iOz9M0LtjmGK8
         7W4oPETizToG2iy7JlRGPJwzKj1Jfw08yBdBvJfxzTxpVac40xX3u87XaDymwIk9
         8K/8Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgoKakO3uJEbz+aqc7df4MvMArILyiwBk8
         pUWJvLOD4jvewLC7OdJEvMoxUrzd/ke8cv/JvNj/mLuIPJk88ZLEu2J0qbuDzLM5
         Ctsluyt1gTyqsNi7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzBRL28XQoMvStGBTyxn5i8w67/O0g4sbvPspC82E8CvfzaP7wxJ2C8
         7mVqPPL4Ebo0Ho25NH4vvLNgbLtlimy83VMAvWLIGb1LQZm84eW9O6gUfzqoeIy8
         YIO0vPoCI7z0QPK76QX4OwM7TjwEcCy82zk/vKd6nbtYbbO7CMcnvJHeubxKA5e8
         UNXnO81ZALs/OZG8ku8AvYSpK7xEkca8zkacvIEuBjyRLOC7zNCOvIpoBb2QPSy8
         Mzn5vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgnieMPNAOlLs4WSK8df4MvMArILyiwBk8
         R9Pnu0stnTtkUPU7z/WguQLAKbyatPG6vnsnO8xeMjyCFma84gpCvGrLULxjF268
         p2MkvD5jIbzinw49C90xO+7aJrx0wG27JlIDPOltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryKlcM8xIGiOytGBTyLYDi80Ha9O9mamTvGgjG8CT5UvPzaP7wxJ2C8
         7mVqPF2FVLqQ9K874RwgvLNgbLtlimy8uuy1O26ECLx5+Ya8yk+fO+L1wzv7f0S8
         1mYKvJegH7zoKUe8vlQ1PO4c3zrOFiK8/b+BPKd6nbu0Z2m8+lCmOyzq/buRZ1m8
         3NduvNEMFTxK0/i7+wMNu1BCsbt6KC08XvUxvC/8zTt0VWw7i85dvNn9abyQPSy8
         9H8mPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg3Z8OPaOpmbw9JiS8gWJSPN+t3jxNF8m8
         EZuNu9sVAj1ZXPQ7c4LUO7SrrDx+LzE8NGBKPNqEgroX61a8M+ypu6/cdTuE2q85
         Lq/Cu7E14zuaNgE81lOhvI7nmjvp/6E74qCxPE452jqPOv08CCLdPeub5juVyQe7
         +ovnPJKA3zyU4YM6WK70O7BhJjzyqqW7FB4ePds7OTxoBZW7hENcO+hd8rrmljs7
         Vruqu7G96LvpaQM8wyrUPLNgbLs55Gs7bIrmOhJrB7x1vUK8AwsLPTcfDjzC+YW7
         IlRcPMCcazsNkqo64TLtuxLDcrxhVA88oAx9Pad6nbu/EN06HlAZPGq1hbtrugS8
         UvoCPfwdKTyxzCC7P4tOPCfcaT0Q0lA7tyqdu9z8DT1ICyk8E8rOOsT7azzXjxA6
         0kBQPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgyOaXO9bPF7z9sb87df4MvMArILyiwBk8
         9PSIvD205DswJLi7ROVFvEl8Xrz+gE+8IbvWvPgQ3DqWh8486fUTvIBJDbyNOOK6
         xZUwvM5EkTyfpAe8rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwZ9YS8bq8YvTZ9RzzRL5i8ORwBPPU7tbtOb5G8sIcCvfzaP7wxJ2C8
         7mVqPJQWK7ts6Im6NH4vvLNgbLtlimy8rhQAvReUIL0Ii5e8Xr71O3cspzogrpK8
         jkPIvK0hLrx/gwW88RMPPLS9QTxYHyC8yJZPvKd6nbthK8e7Gts+vOgR07xdkZa8
         FpPoOz5eAbtIuZK80hMEvYSpK7ygD/28hf2bvCDEBDwk7+C7JJ+OvJKbAr2QPSy8
         ZqPMvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfCoLPRy8ibzHETq89dbxPN+t3jwMbwS9
         obMQvIEqtjz4Eo878DuBPFJpBT2sU4M8vzOEPB9SHTxHi6W8DslevOPqdrzZI4u8
         8OhpvHdherzeVUw9Xp8CvIGO07uYzfq6kN6dPCUacTvZO008EqZuu69v5jyVyQe7
         ykf/uly+NzyHkMU8d6aMPDZ9RzzFQFe87K2dPNLS0DoKmhm6gBnAOsKPyTv3g607
         R/tsvJ5YkzsmGoG85TxBPbNgbLt5jbE7NyGbPClZijt5l1a84SOXPGXdDzw52Lq7
         F7Y7urQ7FbsEif+6NgSqu02nRTkGWDK8od5HPad6nbueQM+5+eNkPFgASbuGe1y8
         AqCYPGIcaTtujym72/pWuoSqJD2vs7I7GeFdvPjGnDwMaau5XvvPOyhiCTzXNg49
         XKH9PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgmjaOPEr2jrtilyi8df4MvMArILyiwBk8
         Mhzvuxp2oDuTmvk7DqhdOb0LQLzmBBi65rIOO9lR1TtbJmy8riEyvIy3T7xnCHS8
         +mpFvD2+Nbx4iCk9px2GO9I2O7zhOee74EvsO+ltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryXncc8X9G5Ox7ahDw2bzS8/UPFO2dKpDvOUDW8XdGKvPzaP7wxJ2C8
         7mVqPBTf7jvu/hS8w10qvLNgbLtlimy8bcOIu3MoiLzTjIe8a+kgPG3pMjtI7Au8
         R1ONvGOi+bsjWOi7DA/WO0ZD1Dsbq2O8c3s+vKd6nbsdrQC8kqr7urVOjrySuT68
         L0erO/td8zslY0+8tsuHvISpK7xtOos60746vIAszjtm4UE7EicZvOPti7zePhy8
         IL2puw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7q+PPM4QjrvDmSu8df4MvMArILyiwBk8
         Bzqju91SkztnGSI8HHQ2vBFmXrzIy0q8XMaXvLsO7bhFyDg8YWX7u5fiorvcdvK6
         p+MBvMz5fTwARt66rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwtaF+8KEKhvB7ahDxjFOG71uemO4AoLjx/LS68YN5hvPzaP7wxJ2C8
         7mVqPFBB6TuQ9Ae8w10qvLNgbLtlimy8U2TvORaaSrxY1XW87TJKPIVPhjsOF7i7
         sJ0/vLy9nrvRLUC7tUGyOSot2DsSX2G8HeqqO6d6nbu0If268OFbO53ORby29gW8
         s82PO7IdRzw7viW89vUGvISpK7zbOYY8Gz/su7hVsjvM2Ac8KKsSvFMIcrzePhy8
         tMYHvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgdP/qPCicirz3cdu7df4MvMArILyiwBk8
         aDwcvHpWszyhSww7FmwCvMgfLLphFI67yf8mu0YyTLv3qsi6JVF5O+8Hlzupi5U7
         5RLXOtHtOzvh8PC7v87ZvA1TOz3W5KY87jq5u6hs0bvaX405OvyjPa9v5jyVyQe7
         u0eSPRS8GrzNJ3W8e4QzvB7ahDx7XyG84ejfPJ7PhDv7oLW7P2+UOjYmNrssJXA6
         CNjsu79tF7wzsr+6n//KPbNgbLvOY0k7wL1eu3xHD7z+rCK8f1kMPWpIFDw4/Yo7
         P8AfPFFBNDwH0II844HQvHSfgbvFsn27ShVqPad6nbuPcas8fTpwPNcmYzuqaiO8
         mKrtPPE75DtlsF67P/tNubUD9z3dQeG756EvvIw/1jwg76o69qodvDUjKDpNYvg9
         CYMDvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgvOsDPXVEgrwwAzG8JfLyu5Zr27uiwBk8
         OWUbvIucszxUapc7UhOau0otYjzgugm7v3lTPHsDWrzhW268GS51O6ZuuTxzaMc8
         HRHuO4Z8VLwDij289lM2vVmFjDzp/6E70TOPPZGK/DsdRLA9d8LGPPzqZbuVyQe7
         /PJ6PPD3Oj0o7zw82Wq2ux7ahDzXJu+73m0DPURSBTy5izq7yzl8PClraDurdb07
         VkDLuwfQQbwAc5s8NF0OPLNgbLtsplY8FNliPCS7Qrroyym85vQRPYadFjzwarO6
         vFOAPPA20DrNbDM7z1zlu8yjibz2hp88hew5Pad6nbv0wZs75rZlPAHQJLtUHx+8
         cLjrPIp4AjxgQvS5M86LPN16xDy5ghE8u+zPu+/QDz0duOk74KkNu0mMVDwJ+Fg8
         azLnuQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQACHOwTuGrzV1tQ7df4MvMArILyiwBk8
         vCaIvBXy2zuKPsC73+lEvA2FWLy1xle8zrTNvGiBqzsxONU8AH9LvEa/KLxB1pK6
         lscVvLc96zuNvaG7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwBM1W8le7ivN9nlTwUV5e8c7X9OwbytLtmkZC8w5b5vPzaP7wxJ2C8
         7mVqPHf30jmoN6K7NH4vvLNgbLtlimy8Gd28vNgJEL1bqou8JYIDPOIu8zpMkmO8
         1g3HvII8KbxUIBG8Kr02PF3S+ztNeNe79itNvKd6nbtsOA+8QY6GvF0d1rz89ZW8
         wK/pO836BLu+8ZO8ZogAvYSpK7wtbNW8DRyavHbGAzxYG927qoaMvMVi+ryQPSy8
         quDRvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgECcxPB0c5rupKPG6df4MvMArILyiwBk8
         ZY1xvAGR1ztrTDi7tL4mOnb6LLxN4DO6OYs4OXmz/DsyV4G8rXtSvBVnaLxK43O8
         T01pvEDGgbw0NkA9sizcOu7aJrzhOee7bVtSPKhs0bvb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwXtMs8TYm+O99nlTyi3Ue8oOQoPMjMTDt73d463jIguzYmNrvmljs7
         dpLuu4fWkzvXPn+8w10qvLNgbLvLMrE7Y6+KPK6UCDoavES854GIPORsyzv+Vii6
         iiQku73wZrt1KC86UBhlu3ZFfDsPUfq7rDEgPad6nbsoQU07SYHuO9czibsEyUu8
         5Gs9PEX3vzvgILQ6Py3BOg/8D7x23/481oshvM0qBTzr+NW5GNI3PGJppDvEkyG8
         uSeWPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgKDyQPGPRi7ssvC28df4MvMArILyiwBk8
         7yedu91SkzsIFCU8PPM2vFMNXLzUNkO8NfOXvE0ggrtG9748+AcxOxhnoruIFtq6
         xYWHu67jDjy/Awy8rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxZmIS8Wq+wvKH1pTz3Sha8+DG8O6aw8TuXQSC8U7t6vPzaP7wxJ2C8
         7mVqPLXb2TrOSwW8NH4vvLNgbLtlimy8gEfsu5Jed7w1q1a8AuRoPKSapztMJqi6
         rk3Ju3gFb7t3FT868xB6u6JVtDs1RR28xqKzPKd6nbtoAXw7SXKLO0MS2LvL/y68
         FPupO4n8CTyftUO8JxpqvGwgJrzGBbI6Va70uQ/SwDumLkk7khy/POP+kDtChOi7
         3XQVPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2RTgPBSbjbx6Mqm7df4MvMArILyiwBk8
         RBoSvOQVuTzqX8s65WP8u3I0sDqWAoq77cUEu6r5Hby7Qd+6u6WzO2G/0DrOqgk8
         dqCZO4StqTscCJ+7v87ZvCGbRzy9LNo72PPPt6hs0bvZO008OvyjPVyZpT2VyQe7
         6BfvPRS8GryHMSW8J2d0vKH1pTwtvCi8ZSDTPDt+TTvmkCS8wVZyOf6V+bt3QbG7
         kaRWudqFPLzQ06o7m5rtPbNgbLvyRK067rDpuxQFU7zBxxi86UEIPd26FTzj4+E7
         PU1MPHrVXTz5p5880OfzvL/LirtM+Vy7cXpkPad6nbvTntk8qAOVPPa83jvyKC+8
         D97XPFlY0DsrSZ67FmsvO6pp3T3sFDW7Rq6rO1qzkTyXrQw7ZQRtPMICRTx72Hw9
         spE5PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXnIgvP3k9Lv97YU8df4MvMArILyiwBk8
         7326ulVsyLpr7T+81Ko1vD5WTrzVFTi8YJquvJ+3R7vnFMI7gr9uOtpxDbwfCwW6
         ZtDzu7iMljxjkfG5rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwRC5e8TOzpvOd+DL3paIi72DiHuXG3Orz+A5C7HXBUu00ZdzwyC4s8
         cN6YvMVOTLwjPo89N2wYvLNgbLs9YoE72cihOxCwCbwI89K78Le/ujptN7yPqBq8
         fvQvvBD1HTznkDQ8+hd3vFAtTzwZVh09zNk/vKd6nbv2C9I7EJ9PuyX7bLziUI27
         b5knu+RwAbxpeIi8ft/dvISpK7wjufu8mEp8u0Oy77npVU+8Cc0BvOuPM7zePhy8
         Qs2quw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7y2MvCc+ObzPyNo8u1crPO/8kjxh7wW9
         0rYSPJE/sTtcH+68rRatPO50NTzPuFI9qlhOPI1TSboXyJa8ZKtivHRnd7zwAYW8
         yGRXvDvIKLwJLmc9nD4pOgl/Erx0wG27XX4QPCUacTvb+r+7EqZuu/zqZbuVyQe7
         dfsJvMl9sDwBNsk8KCmGPMfG1rwssTY8ZvcUPMTlGr2SvNw663HPu//62bpOels7
         3GdvvOS2crt9CD28UT0lvLNgbLtv2jE891HpORnIxbt6pJ66JR5VOybVtLzZhEk7
         /f0nu0z5ATyVgls8bWK9vMewKbwsiqG7+49Qu/u5ObtTS4Q8J+MnPDz5/7qBk7I7
         uwXtOyec4bxRbbQ8b6/ROyeFFbzcFYs8O5QYPCAu4jtSGQS9EzrEu9SX8rvEkyG8
         qp2COw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgbgbbOvlJIbsFH5o65OdlPOo3rDz/Dsm8
         JzaCu6YzgLtSJQU7+JqxOyphZrvgnn47owMOPOzudLwZCZy89SJJvPh5PbxVwxs9
         CguVPPu1Obwrcww8IMtku07OMrsGmcY6yENMOgdEQDzb+r+7EqZuu/zqZbuVyQe7
         fZdXPEkpoDzWGRY8jIU6PHroZrxZHw68Qb4auguMCjotCJG7vWmkOI8VRjoVlwY8
         JgqMvMZSjLxQExE9NF0OPLNgbLsTrpM88Uu/PGFnKjubdU285sFQuuW+RLqTUkm8
         5YQJvJ+YCrzYpwO8UWWHO6Osirzclqc8QP1XPNJKhTvfsLu79qehPOV47btyQpa8
         rAMNO/kcUTpzvEm8GW91vISpK7wEFjE8FMmBu+33Qjo8TS67dNwnvMf6ALwhrNw7
         pn5oPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAge4nuO+TAirwEBkA8df4MvMArILyiwBk8
         L31nvJnPWTx9K9a7ICysu03PkDpX27G71L0DvD4QOD0S8OS7Pu9QvI/AW7yaBUa8
         Vt9hvC2SQryyi6K7kJi+Owl/ErzhOee7fyNRO7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grw20sI84BY4u99nlTxWAF28XmwWPLZIErxSGgS8Q310vDYmNrs9L+E5
         KZ37u4wgRD2wBUG8NH4vvLNgbLtgIyM7AFiEPHk8Wrx35nm8pQ61O+izJbw1c6O8
         j1LzvIbVNrwLJTi8KHkCPKVHojz0MdC7nd1TvKd6nbv2dCO8ZsO2vCgPGL3b3HG8
         FGkQPCsbqruxOeO7nKFlvFWXILzIeZ0860JTvHsLFTwULCO8Rpw1vHihdLyQPSy8
         tIRTPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgs7tzPAMUJDxE0L+8df4MvMArILyiwBk8
         ECF1PMux7ry3kTs9QjG+u+YMN7w4bvW7so9Huo02zbtO6oQ64tyfu2caFLzNNIy7
         CiOEPIWiujyUmiS7vaN1Oz7hoDx0wG27Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grwqqe673glBO0SrtbxVsUA8b+oAvTalPj1MBbi7tFQ1O4ohErxjYCC8
         LfjtO7EzW7y/gM66Ya2wu7NgbLvX7xq8xxnUuokq6zuLMDE8xMUpvJf0qrrHBDy7
         8O22unRt4rt4hb27OCMTu4UtIbw6r/a7hJkSvKd6nbsfAbY5tai7OkrJRDoNbhw8
         Thg0vLSs+Tu4Lj48tHSNPAAZBbsYM6M80/GcO1ns17wq4AU9btYHvOyn17vePhy8
         HbPMuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgB72BvBKtLrwCNMw8ot1YOxREuDsI6QC9
         U//MPGN82juN7RO93+d7uiozHj3mkeA9AePEO9I4Z7yV8Xa8RTpKvKhxXLwHO3q8
         KbC6PDw7uj1Lzyy83mwKu3SHCjwqplM7fyNRO6hs0bvXptE7EqZuu/zqZbuVyQe7
         dfsJvOtIlDzpdL88T2YrPESrtbzcd6E8On05Oyqx0rySWH069IDgOVLbdjosJXA6
         TwZKvEx27LsyS168kHP4u7NgbLvr9YQ8ffXRO8v/JDqypIs8WTJsO+AU7bxuWSC8
         TiAjvCFPGrw7khq86dimO/zlA7yT+wi8SCsovKd6nbvTZNa79WNuvBNZULzx1ac8
         E0SbPJaLWL0P5m+8vN2XvFWXILzdl7q8XETnO780+btaNtM5ikVIPK+tbDzGipi7
         q+vEPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgNAoBvVd8Y7xfRCs9df4MvMArILyiwBk8
         d26IvLCPvDuC9Cq88OxFvIJ2VbxsUGy8sHzKvGomUboESbE8sLn+u6EhK7yImVa6
         IYMiu052aDwg3cO7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryNCpO8+D75vKH1pTzWWJe8bwTYO5B5Mbz3YpK8z10AvfzaP7wxJ2C8
         7mVqPIneibpc5gY7NH4vvLNgbLtlimy8C4gBvcsoJ73cwbK8D5cePAm/HLxsu7G8
         4HP9vFJ0fLx8gpS8WHGkPPtb4LvQK/q7hRRTvKd6nbtqs6W8h4qVvIjOI70G1ZS8
         Qui2O0Uy5LsgxZO8OasAvYSpK7zfI/+87eebvKpt6zu4oz+8Qd2PvGtQBb2QPSy8
         urHbvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgo1rJPBHO7LuQc1y8LK4CPeo3rDzVXAm8
         emgBPQdGoTz3ETA9gmijPIeEET0utgM9Nwb/PEKjBTxMef67mmDXu7XKkbuC7iM8
         mrwRvGkOLbwWi6I7sHJEvdwi6DzbhIg9aKlSPZGK/Dvb+r+7EqZuu69v5jyVyQe7
         PSePPBt63Tv0FXu8WHrnPIzOBzsP1J884h4pPSBxwjxLPoE8T/aYPANdjzwG6648
         SYJpvPHGjDw0ua086tF6u7NgbLuUaPI8Dc3ru09KqDwSkZc8YhE4PTpqiDwMico8
         aknJPABMED3Tufk8iUlWvIzNmjw2lrI8vyuxu6d6nbsD+f082G0svNyV0zy5zVE8
         PqQdPV42lDzRZcc8JkLXPDed6LsgFzC8L0mMPF4LLD0wXpA8cJ+1O9jPUDz3McO7
         KFAPOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgq+nbPIcxYrzw8gm8GoStPOqRCD0p9ae8
         UEBDO0NC0DyOOzE8eIIrPaL3KT1C8648v0TtPMV4Obw9cH+80UqKPbx9/jyF9lG8
         Nyc4vLOEkrzRAEG8QjnzvPjG0zyqEd88kN6dPOANVT3XptE7EqZuu/zqZbuVyQe7
         ykf/uvRcrzyN8oE8g3ziPB7ahDzcFi+5CeusPB7xHTxj5cM8WqT0PMTLHT1nteo8
         v5WqvOn0cTxcfwC8IUSHPLNgbLu9cJU8o4HYOn+85Dz5V7k79jKbO5XDEj3PL5M8
         V5HNPNTxFj2An+k8J5KFvN8fCDoBl1g8YqKAPFN5kTprf4M8uOwsPHtDtjwknra7
         vfzNPNfsvDwSvaQ8xAgNPQuNzzzLWI+8OzA1PMvVcDnsIdc8ss7zO/z6bjydz4E8
         wwx5PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgiBjOPKTcSLyBFQ28u1crPOo3rDxOAQW9
         ZCCtu/53izzjZrs70DANPSNa2jy89OU8x4mwPBlGC7sVGpC8R7lavKdfgLwqio28
         g0pRvITlKLyhrG49euCqu07OMrsqplM7XX4QPBOhkTzaX405EqZuu/zqZbuVyQe7
         dfsJvKiyzDwuJcU8b+fKPN9nlTx1dDS7SusvPF/eWTxRi2c8RW5SPF9pkjy/9aI8
         m549vOzOpbocUgK84LbzOwQJEjzJw1M8rM2VPOWbejz6+s87Uvw1vB38uDxQEaw8
         EPu7PArAAD29qbM8N9ibvKecIryz6447xZtnPJCSKbsi9aA8wzq1PBx8tjz9gku7
         voIaPM9Eujt0YW88D3mbPH4DsTsoGL486oADuy3pWbw1LKs8JHkbPGK3SztQFGQ7
         n//PPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgSV4hPVi1Obxg1bK8L8zKPOXMIT1JP+G8
         PfMqPA7HET0p+Q49RCMAPMun/zvWuDU83Ni2PLam97uCFZc8nZJxPcm3djjTFke8
         21g/vBNyj7y3Uha84lEGvcF+/DykmQQ9JlIDPCEPEz0j0pg8OvyjPfzqZbuVyQe7
         XPgfPViFtDzD2208rsWkPCtGBTy1uT08qYcmPQo+/Twn3348wf7WPNtSLz2Ho/48
         8RzOvFZI7Lr8aQY7yAamPAQJEjxjzLI8jSg+O3IevjxQRLw7UXnBPPQ15jxOBec8
         Xq4BPRrbID183gk9VQXWvDmbFzyVx2w7VfctPFN5kTr12Ak9bD2ROxY0+zzVho08
         YrwzPbwK5DyCYgk8zgGKPEXp3boG9vU79dQyuz+OszxqRqg81PyGPMPv+jyLc9Q8
         10IpvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgPynePGyDVbyURRu8mdckPeo3rDwvqx66
         QolmPP1SBT1B7qg8qV3DO6dAsDwRncw8JKmvPEC0E7zLVGa8hp4UuyYsojud9jo5
         j8IAO3M1KbscpIQ8b0OCvKvyfrkGmcY62PPPt3Kgsjwr0bw907YnPq9v5jyVyQe7
         fDDEPN3TgjuQ2068Je2RPN9nlTyT8Vo8wtRgPIB0AD3U3/M7kcqmPJWnJD2TQhA9
         GauVvMkAcbwtD7E8dKWWPLNgbLtQPtc8S/ZOOzevkzzp5Xg8HMUFvEmR4Tz3cWU8
         4SerPP7PCj2y07I8MSLXu3lOqbxUq/M8W/qJPE0OVbq0cwQ8J32oPNEZkDwUep88
         uDaePD/NwjsxF7g8LZfNPFJEozyw7DI7zL85PJT/HL0b1js936Y1vNM0Lbt4iai7
         VIzRPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgFMuOOiWv/7tLsPA7df4MvMArILyiwBk8
         8+koOx+O/Toh3F+7iP0rvMbNTbx6tDy8Hgt9vLEpq7vueLM75UYqO4wDubuzsw+7
         EunvuT7FejzGxcG6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwJw5y8GT+RvPbMRbxTohQ6ZMawO0Y6j7tQClg7WjP6O161xDyfB488
         c/QQvJ82UrutudY8OloBvLNgbLuc9nk8IwWPu1+HEzyyhGw8rmQcPPRfqbwZIzQ8
         b3ULPMsqjDxRkXA8pzWXu6GYsrtq4BY9JJMVvKd6nbucHPo7ARD3O6pTRjzjKZE8
         dcbwO1nQJ7y/fAU9ETC6PH1UvLskKqE8BaaLOtF9pjsMXom7K3I3u30qgTlG6wa8
         kJh3vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgkoJrvBQ78ztqrZI7zAtuPdro9zyhZtm8
         GC+BPJs/KL1n5Fs88fjsPEAguD0RGsg9vyn2PAaaHbyP+Rk8JenHPaMSJbwnJH+8
         Rz1NvOAzlrzz20a8dxUCvepScDyYzfq6ao/SPKjOKz2POv08d8LGPOub5jt212g9
         +3w6PawyWztKgLM8lrXnPLIdWDjid7k8UFwdve8HTTtOlZo8P9irPAFt0jxYEoM8
         zfX5vPQBDLzoxIe8g+JLPAQJEjyRu4c8NoeXPIEimjzbeKM8+lEvvQ9FUbmpbHE7
         H9sTPJv+DzyCyng72EYFvF08Erxjc+O7a80FPKP6YbqIVak7GbYjvIEe4Dt8oM48
         TP0cPDJyJb2owfG7+L42vDed6LvBYoy8jU8xPJ34mb1VeCA9WFSCPAc71zxbzKk8
         /4OVug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAghaOmOsAYCryGqgA8JfLyu5Zr27uiwBk8
         rawVO8keXztQxIy7je0qvFU4sLup3Pa7A2a+u4yqPLzBDRC8B6vAuwSroTorlC49
         fZouuwNb37t+rhe8+hIjPLjWqrvhOee7h3oevKhs0bvb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj2pSqY8img2uzZ9RzxdN9q6Bp+tulZaF7uAFmo5J6oAO9XWjTz8MnY8
         XCHEu5bPartf0oY7y/Hju7NgbLtWukA8gVAtu8u+kzrvd4S7YKAqvJxEqTvxT/c7
         K2I4PIIj1jykl6g8TmkVvAn7Tbru5Bc8VQZHO6d6nbsdPYc8qqmWvF6pGzyMtDe7
         VC2guzYYEzvky7s7ETT5O5X5hLsGE4S8Dn0buzdP2Tuy/g+8eO69OxmNoDvzgvi7
         +ImivA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAge0s/vFz5mzw+rCa8dCppPeVyxTz8UGg7
         0s82u0oQAb1J+IY8MKMpPLAl8Dz2yxw8SY3WPIKH5Lt0Do67/eRwPWS0SzqkQg28
         Zi6bu7usO7zaieW7FtoVvSE9tTxI11E9LeqCO1hOPD05Xsk97CMLPgRqHj2VyQe7
         fZdXPOtLzjr7aEo8TiefPB7ahDwW/yA6OEAsu4ANWzyFVu883gMDPWWpRD12Qw89
         9+14vFomP7zv7UG6VPi3PLNgbLs8KqI8drwKPGqs3jxTwJi6ebVKvI67vTyB5zs8
         ILOMPGd/gjxg9IA8ByJlvDypfrwUayQ8ylO1O/u5ObsIXl88bs+qPC8rkzypjmO8
         LrtzvKkQEDw/aYw7e800PIqgsbqltgs8bEMBPM624zpUK448c1GaPNSkzDwxdMw8
         nZM8PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgSODfPBgBjLxcSq+7df4MvMArILyiwBk8
         i0kjvCHdrTxGXY467XkJvCovq7oM9Ky7llSou43p9bn7yo+7nK1hu/2Z8DtnYw88
         +Bk2O8Kidbt7+N67GzWTvCGbRzwyQyU8vqYrvKhs0bvb+r+7CCLdPfzqZbuVyQe7
         KWrdPRS8GrykM428auOIvIzOBztSiT68/3jGPNUy6TpxhUm8n7Gsu/zaP7wxJ2C8
         7mVqPGBOa7uDW+s7d0IEPrNgbLtlimy8VFv7vJVWrLwJzU27C2C4PPeV7rsEGAQ7
         RLG0OwYr5LtNP7y78MkTPF08iTod4Qg9gMirPad6nbt85+i7EOwPvO4XhLtxsvO6
         eCmDPMrBpbuEAaE8RoltPHbflz0neD06p8BBvIkgzDxT3Ic5idQ7vMHMNrtBMAc+
         pUTBvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVW0du9ScJLygiVA8gWJSPOXMIT2bGcO8
         nsCpPAEO4TtrXjS81YNIPbYU8jyN8fg82CvvPM+tcbzkeaG8exNIvEKZRrwDaXa8
         hS5JvPRAF7xNeoo9/9qYvPjvEjsqplM7PhyKPDCORD3aX405EqZuu/zqZbuVyQe7
         fZdXPGPlIT2HZcQ8MjHhPFNVyDvozCE8LROhPA84eLo8VRk9YdC/PNtfSTzZytI8
         I6QJvbi3mbxNabC8ioetup2ZeDwn4/08GkbGPA6wzTy0GVA8DfUMPBxrK7ylNmY8
         3TyAPJhw0jtlbi0839Q/vGZtgbwlUiW8//bwOqWupLpouCc8lgdAu48/UzyLLJk8
         aUwSPGmodrz9m5s8DHuHPGav87uh3EA8OCtXu/XxczyUM5E6EwDGPM0oujwJNzs6
         nD0fPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZDMcPGqTIbrMEPe7df4MvMArILyiwBk8
         MyOBu+WHV7sFSBk8adzbu7B88DvfMxA7vvRTu5jxDz01+/c5fywHvI7zRrx1cyC8
         RJsevOmii7yzxkO76q0EO07OMrvILAk87jq5u1XeGrvb+r+7d8LGPPzqZbuVyQe7
         YaFcORS8GrwUK5k8ZYGCOt9nlTzfYwC8vI8qPDO33juQa+u7ojZvOfzaP7wxJ2C8
         7mVqPD0fpTy8rj8757M1PbNgbLtlimy8kjvpO/o/m7vhsCC8xZ2+PF6CuztE+rE5
         MwSIO2Noybuu5pa7OrScO0HbjjqCaSI8kBCfPWTCwbpODD27YfrLu5/11bv6UBi8
         sxlsPHiTADwIJpe7URiGO02amT18L9a7jaGPu8avmTx9W7U6J1N1PN95CzwBwJE9
         9qOpOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgtnCKPHNIk7sN0B+8df4MvMArILyiwBk8
         LnTWu4dQqjvYqwk8Q+A2vMP9V7x1SC68HCCYvONhW7sHNxg8PjQ5uz7Om7uswYa7
         vIZ9u2DPnDz0VRC7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxUtnG8PQm2vEri97xa7+m7L+miO8A+HjwMA3C88aiVvPzaP7wxJ2C8
         7mVqPGPbVrtBY4i7NH4vvLNgbLtlimy8ynShvOBIdLyWHmY511FePHSyh7yIakO8
         8AqHvIbVNrzXdh68MGoBPE62HTzm5j68E3VBvKd6nbtR8Pq7XwS4vCj4nrz0Hw28
         tB6eO2wqOTy6NIS8t1qSvISpK7zGdNe7eyH6u/c9tzubDto7madYvF64k7yq6Ca8
         g+bJvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCgKMPBpLkbszkCO8df4MvMArILyiwBk8
         Ci/Hu97PnDsllRA8eIY0vK2wSLyCoji8IcOPvNLqsLuazTi7CUNXOJA+BjzrmAw5
         v6hdu9SbSjwIJHG7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrymHjC8Apy3vIlU57wvQPW7rDKxO2f5JDzF+YS89PCvvPzaP7wxJ2C8
         7mVqPAYFErschae7NH4vvLNgbLtlimy8htmrvL1J3LyNXMG78JAXPKEqbzmAE9e7
         DQ50vKmIILyslQS8fuPQO0+bqDpTwVK8sfdDvKd6nbtN6ei7wvmVvDUNkLzzP967
         8qjGOxhd6jvX00K7r5NKvGwgJry39Ve8NYQEvCx7wTv/Xfw7PbF/vI1Yrryq6Ca8
         xpShvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgvueOPNhTkrup/ie8df4MvMArILyiwBk8
         oMGnu6MpmTu2sB08slw1vJSzX7xNaki8SX+bvCZGHLvsQDU82D2Gun9pFLwHJC87
         MThuOAf1djufy4u6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grw9X7y8oQCtvMCPlLwFqd27mASiO7IzFjwSal+8AX+SvPzaP7wxJ2C8
         7mVqPHkBGzto/pq74RwgvLNgbLtlimy8NSJgvA1OpbwAHAa7kQkBPK/eRbxBJ7y7
         4INEvOelLbzt2ha8Wf8KPPvHuztuqT+8XVMzvKd6nbudXBa8n2ZpvCnFW7wVOwi8
         Nk2NO7VsJDyK7De8Q+d3vFWXILzbg7u8bmYvvCQYurmIYok7qhP6u1Qyx7szo7e6
         oJ2QOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgldPnOgGmAjvNSW67df4MvMArILyiwBk8
         sVR0vHKyATsLfAG7fyKht+N9irkPB4U7GZXUOw8NBrwIEIK8cLibO8/Miz0l+he8
         6+k+vHpOkLx1nx+8YRaFvCE9tTzZpBI9ytYqPKhs0bvXptE7EqZuu/zqZbuVyQe7
         8IiGuxS8GryakDy5uJMXPHroZrzZF3S83egyO7iSXrpl3XK7r2uqufzaP7wxJ2C8
         7mVqPKgncDtaTgw7rjLuu7NgbLtlimy8/0WbO13gdDvTNz+8AuiBu/+oEzw/UBO8
         /95ivNcjS7whB1a8cRRFPO8ggjvwaQK8XVMzvKd6nbsWdFG8CmwxvF+wPrwcDRu8
         2L6YOx4FCTwaNSu8xrZMvCeFFbyTldS6OrN7vKkSurvAs986wwEsvKRKFbzEkyG8
         FQmOvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAggJnwO0m3ujvrekq8df4MvMArILyiwBk8
         P3n+u8pZBrwtaig8Nt4FvEvyczufWCq8ZCL1u9XXLbz0dCa8JKwFvD3I4LstGxc9
         Dpr8O+6viTtPcBu8TiESPIGO07vhOee77jq5u7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grxb2VQ8+nK4u3roZrzsKRG8KrDCuy04NTxbGke8DadfvPzaP7wxJ2C8
         7mVqPMX/Nbu6PEI84RwgvLNgbLtlimy8Eapru2OvQLy1uAu8kC1Wu4QXuDvuZpO7
         A9kuvP1vQrxl+EC8zQVCPHX5jropgJS7ejNCvKd6nbudJkG87EwGvMrj+7tuGge8
         ed+VO0CARTwpUoC8KW+hvGwgJrzX33i8MkkjvInAgbwe3ig8E99ZvGbroryq6Ca8
         5KFvvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg0IfxPL7AkLwQ09e7u1crPO/8kjyjRwS9
         CmsVvMx4vzw/mBo71SyIuxeaJjqxOnK7QLFfO5gWbLq9T3m83SsFvIWPxbu4HQu8
         5LOxuyISYLwlSRU9it43uI7nmjvhOee7LeqCO7gGt7nb+r+7EqZuu/zqZbuVyQe7
         7T/Nu8l9sDzpvao8Y7GrOitGBTyXzva79QjjPPsB8juys8C7ZPg9OzmxkjsJZT48
         pHStvO2/n7vLLTq87SZ/PLNgbLuFd7w876O3PJ0IVjpj5mO8Cc6fPND13Tv9Tqy7
         LKusOyGYijrNbDM7mWEhvPNINrsxz0O8p5ZLPad6nbtsfsw7HKZvPPQY7DpDVA68
         pm58PNd4EDyvs4E7Kfw+PJbD8DziZbE8+WT9u32gBj2xH7E7JDAbvAqW3rstN4O7
         pFsCPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfXSOPMntiruvJSu8df4MvMArILyiwBk8
         5/e5u3zkmTsX8xo8MbYxvMzpU7y2OEK8mjWHvPU3SjsZlSY8raS1u1RlLLxlt/W7
         Xm5/uzf4FTybsY07rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grw49Cq77vWOvLBhJjyxjAm84UYOOkF1Izzj9Uy8LXlYvPzaP7wxJ2C8
         7mVqPNX8tbv2cQQ7y/Hju7NgbLtlimy8UkemuwDWFrz2d4W8l5QdOtvp1zt3Nxe8
         WGGpu1mkobv6fh27a/qkOk81tjtnSl28AoAevKd6nbsZBeu6EBKBPC5ovLpX+l+8
         dmwJvGPbAzyikA68/Qlpu9l40ruim2g8jb7suyMhuTtoCgw8eluBvMQ7rryQPSy8
         7lwkvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgFnH1PLNBgrwgaBG89dbxPOo3rDxyQAW9
         O1rUu51fvTwFgL471gpbO7epsjxZsps7lH9RPNNAHzwev5O8cv9NvLgGULxD+Ue8
         NYArvM0zkbw2mCo909wevLjWqrsODa+7ao/SPLgGt7nb+r+7EqZuu/zqZbuVyQe7
         /zs0PD2p/jv7Br48miA8PLBhJjx8BC284e9OPEdYoTsjXIq7G6oXO8ayHjzJiBY8
         bhuMvLFZDrgwRs676gA3urNgbLtSS308rpZxPKfUfrkL7le85mNvPAvzEzwDrri7
         xFN3OkTeRjviNpA7kLxEvCX+57k7l3i8AZyDPKd6nbuUB8U7/L2RPC+9dDktv2O8
         MCLtu0A07jtr59C7nj6DO1ksrznZccY7Wh40vFjPmzzEtug6B3WXuvcVZjsriLi7
         jFerPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg30+BPLCTgbuQhBm8df4MvMArILyiwBk8
         Z5C9u1TMajuJFA48q9AyvPUWBryoehq8EhhAvPRaXDxIuas6BRrTu5+QzLsiTwW8
         mGuQu9YtcLqjVf86rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzB+3U8700XvB7ahDzxZhG88IiiO1mgozvLW1S8JPQyvPzaP7wxJ2C8
         7mVqPGfxgDyGAcq7UT0lvLNgbLtlimy8s5xXO6jnK7zZ7zq8DCGjO2YzlTvnzyq8
         Zw8cvLqZhbsADHI6jQMUu1A5Qzzh7w88Vb/ju6d6nbt9ZDM7lHobPHa7E7yqbhS8
         FQKRO1CfFTwFx2C8qtt6vGwgJryQXly8d0nyux3cpzss6gc8mS5xvCz/dLzEkyG8
         In3tuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6CeOPO1/kLs+rSe8df4MvMArILyiwBk8
         lorDu2gAnztMKBQ8bng1vNdIU7z9tDe8qM4Mu4BIPLxch+G7v0E1vLXC8DwG/Qc9
         MUVHvLtFa7x0NTC8aXsMPLaST7zEySu8yENMOrS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryQD8g8uHkZO2KDtjyt0t04wteyO1nl7DvqvEC6sGSgucKPyTujgR48
         My/7u1saRby2wyo9w10qvLNgbLvg9uC5oocpPK0GGTtN+C68/3C+O/9hdDvT7g28
         3YsAvMS26LoWc2c7r2tnu6e+WTxW9jQ8QcoKvKd6nbu+4SI7GFVTPMps4bvnRBS8
         QKGGO6ViITwuwGa8xnRwvGwgJrx1GRS88fFmPBUX0juWD+W61DD9PBmt/DyQPSy8
         jeAWPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7aDgPDo0irwshbm7df4MvMArILyiwBk8
         hMoPvGRXtDx2ewg7WY/su4v9UjtyaEq7VeWmOiXo4LuHbOK7OlcDutDGgzwBvBU8
         UkleOWH3cLvZwqm7o3TfvFlWAz2cWUE8LeqCO6hs0btZBss8d8LGPHMyuz2VyQe7
         3HCJPRS8Grx2Mta7B/dVvGKDtjzUvoi7XVuhPFobTDvLY2A85QiAPMKPyTujgR48
         8r/6uy9lgryT4Dc9bcKOPbNgbLvg9uC5C07XOzQxkjtq3RO8ttzdPKMQ2TuQ6zY8
         /Dd3PPMxwjs05gc8FhM1vCU9eLyy3Og8tpayPVN5kTrCNC47/ooyPC5dhzs1wFW8
         57tMPMZATjs28lC7pvItPLKgbD22YSk8E1ENPE6OczxJPro685FxPdVaFD2u3jA9
         Wy0VPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgYEMgvGsn9LuCp4U8df4MvMArILyiwBk8
         mp1vuqbw2br+tkG8Nqw1vOgCWryuKj68EmujvCY1xbpag1M8aOjcuxevBrxtcgG8
         Q2Slu8oIqzyG6Ys6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grzb0BS8vAzSvEri97xiVdO6ggUEu0x7S7wEvoW8W2TPvPzaP7wxJ2C8
         7mVqPHQip7vNMIC6NH4vvLNgbLtlimy8Fxv7vPiN7rxabm271aFJuwViSLyy1Zq8
         aPDMvHRt4ruZ+wS8LW8YPCfwarsRyQ28mUwDvKd6nbt/b2S8zAQDvS+g+LzxJWC7
         RP0ou/isBbxDZ4e8ZJTJvISpK7wtJdm87fjluu7r5rptelq8/qGDvCfS0ryQPSy8
         shDvvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgoLUXvJKJLbyGSZ08u1crPOVyxTzvVAi9
         wpE1vE2kuTsBRx+8HScKPF4UhbrNWge8t/2SOwZycj3DPVS8ROdUvHIIbrySJXi8
         YKBlvCGOjrwiRi28euCqu7jWqruYzfq6M2PFPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvIfn6Dx4rck8uJMXPESrtbxXoDa8+tlwO3LoNbyH4PC7rCeCvFHDHbs2oPc6
         OfLhu4QCyzzQKC+8NH4vvLNgbLsoJGc7HV2tu0asd7zY3CW8GtlFO1jEU7xPZYu7
         TOlsugJgPzyc5Wc8fPfIvBuNZz0b1va84CmNO6aZpTtyZlU8OTQMPUfTs7q0V068
         DXRnO5lc77sl0SG8OrlXvISpK7xc+G88AC3tu0IIAztFgki8RiDpu40IK7wtN4O7
         R+nnOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgAiJgvE3ZJLyqzLc85OdlPOqRCD2KIP68
         hoAqvMB/kTsbVkS8iCwXPAiBtLublwS8khCAPGusbz0UX+a7PkxQvErbbbz0Vom8
         5Wh1vDDmmbxEOjG8RbyKvCGbRzzp/6E7dUiXPIIf5Dzb+r+72KxVPfzqZbuVyQe7
         ykf/ujYs/zzKScU8tlJ3PNK9grvBsfG7FthJO0zrIryOMhI8DiyUPJUAcTxFx9Y8
         eSkxvSA5ij00bcu8pmvePLNgbLvjqAc9UN0SPcDtizzQn+C7RWeSOqZiErzENt86
         AcF5PKXXejwPkaQ8FuAKvWPBfj2ED/e82idlPXG1sjyij9s8qfcYPVHSQTwzH8q7
         wK+sOv+6zrub36U5hqozPMspcj1pmo08H2nmu3nhPDu7r0K8nhkWPJ00nzy/yck8
         ponoPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgs8S4vGV6ZbyCSgw9df4MvMArILyiwBk8
         HLaFvHdg1TtItiW8N+omvCxjJLwpHVW8oV30u8ptOz02ixO8zO85vJ31WbxEaFW8
         vUVHvKbMKLxExda7VrjLuXi9wrrp/6E74EvsO7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryrpLc8Jrg+vKH1pTzaBES8B0y/O9nXK7xpLy08k0EJPGkuPTwA0so8
         v7LevKVvij3Djm26nUw9u7NgbLsrL+Q8qF7vPAwCJTyfQDy8bRpkOwZuMLxEnC47
         Y/abO7/H2Dv6V6I8GC3uvAx9rD3z+4q8f3KCPKMIALuc3Qg9Q1gUPc4gjjuexEq8
         JwGAOxlr6LvgbhM829UEPFo9G7tox/08j1Wlu5GxQTu2N0W8oykrO1JdAjz2zok8
         x4hmPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQ/PMu8Ss/Lu9KV48X+fLu1j/bLtHXue8
         ziKEukybyjkriBe8FqK4u6qyAbwFkvo6h7CYulD1g7sOpyC8NqtVvE0kcrw+uGi8
         EgkkvHbDvzrWczU9C90xO+7aJrzhOee7W5PTu+ltj7vb+r+7EqZuu+ub5juVyQe7
         vXMFPfD3Oj1ygq88gCY9u9K9grtHedy6AqeBOS+yxbuZ5Hm76jB6O+hd8rqgCIe6
         ZJpNvKOn7rsC8r+8lMkaPbNgbLuKx0s87GcDPTIMcTqrOPC7B2PgOm6KHrzh6WM7
         BFVpPExLNzzTc6A8oR8KvZ4l3LvbOQu9Px8wPSUIVDyKcg09RhEGPQZiPDwTQvm7
         bxcRO6kbHrvIRs07LWM1PJjfszxFJhA9062KupLwNbm3pj28yxdHu0dcJDxw2mQ9
         TcC/PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgAGUeu4jTwLuzXAg8VXmGPO/8kjy0tc+8
         6VzLPIT5NbwYxjU6+3FPPabJIT13dUg9H432PC6JHLwxhJu8H8NJvBcTbbxuY2q8
         zLnHPM0XwTxErcY8o3TfvAX3WzwUKPs82bNsPOANVT0j0pg8d8LGPPzqZbt212g9
         BlOUO/8YaDzmW3c8q2/7PB7ahDzQ97Q8aJMZvJZMhjhbv0c9DDkIPSKyBz263L48
         cRtDvGnrPrxR4Uu7oKFBPNkSCz0x7Sw82JVLu4UN+TwJWYo8uYe6u50KgDrrXbI8
         oWwdPK7tETzMDtg78wiMOQpvFrvEK407KB6zunxqEzxpUbo6P6oaPDXBIjz2YAU9
         OrV5O1hLsLwyCSu6CCazuwiL3bt3k2271+JKPEG60Lw3oPk85gulPAlwkzwmW6c7
         ly4KPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgX46BPKN5AbuVWDy8jzMWPdro9zxgdn65
         3ltRPMA8a7vgzd88Op1gPJWx9j1KaYk8Jlu7PMmBrDtRlCW8SoR7O2KqDT2uSOa7
         QDwHvD1VH7wYKjq8WL66vHSHCjzp/6E7WbKQPIIf5DzOH3w92KxVPVULkDyVyQe7
         /PJ6PHINGjyYLxK843SmPCtGBTxvt1880yvCuzcKAj2J61A8PHzBPNxoBT1M4Lo8
         Y893vKUDabuD0UA8fQZ6PLNgbLvJyZ08I52Tu7/NtTxSkSM8tZTePOXTzTxHv748
         0dzSPPv0Bz2yGew8Yf/OvOxmoDy/maU7SaB2O6d6nbsh9Qg9QQMLO0th0DysDzA8
         NNQVPQSokTxg7ug7UCGZPH1UvLsUp/M7VypCu1Oe+7yLiJo8vmOvPFJE1jzVoWM8
         c+oHOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgJR6UO5ZxXzsp4fW7hY8HPeqDczzHkiq8
         YgiEu4e4IbzrdCI8P7a2PGzTWz0EuoE8+5DCPIM3TjzMD6O7O6yXu1rlvrsvWqm7
         MfBfu3eQZrzW8yA8np+svB9X7Dtvhnk8kN6dPCIgwzxZBss8EqZuu/zqZbuVyQe7
         /PJ6PLZNTjvQ17s7/WSyPLBhJjztPIA6lajJvDvSszzfzOI88mb/PHxsRT2zw9o8
         6xN8vMdluzp37OG7l7cDPbNgbLvWhQA8466JusN53jyeE9s7gg1iPANM0Tyn6OI8
         70H6PL5hMj2j5ho9o87xvJWuUzwUMi+7tE9ePKP6YbqyiwY99cHAO1Dl7zxF1gg8
         +Oy/PA8InTwRnqU8btrHPMKC/juxOJ47EOEHPM+UTDwgRZ88f4S0PIVwpDwko1M8
         0mpuOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg1isZOyLxQ7wYDS88acGjPNro9zwKDba8
         QET5PEarkDzR/Bq86jSxPFk8RT2DEmU9YQa4PEBq9Dsw/jM9s2W+O9G0c7xM44e8
         J2ZavIZhmLyCGaA7/5s3u0pG/LsODa+7Ny9FPE452jrb+r+7EqZuu/zqZbuVyQe7
         BArbO9UWpzyr5Ek8e4y3PLBhJjxjcZc8hQ7DO6XBnzsNtNs8oyPRPCHYID3jPxM9
         s3WMvNDaOjtP6P+7a/8nPAQJEjzf9pI88ER4OwKmuzwWZWw80cAQPAyKyTu0L608
         LqvHPMg0MD2aIAI9FeOfvFtlETtL4927nbmEPKaZpTtTs7E8qBrAu6+IrDygkMA8
         /+nCPAPwHryv17M7RDu6O+LpBLzT4Iu7ozWGumikWrzUD4g8rHy9PCEoBz29ixM9
         IRBhuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgzoaqPIr1I7zCN+67jzMWPeVyxTywaDC8
         HiMIPKcZijzrXXM8CKvyPLDIiT0fCN88rALnPHcNazwhdrA8oawcvLs8ibu3igE7
         HYsYvEKZgbyC2P27Zuu3vFmFjDwL8LQ8k6odPKjOKz1ZBss8d8LGPPzqZbuVyQe7
         ETgbO/UX1TuDNya7gx/TPLeYaDz/8Pc7GYlvOyc2mjw0c888cbvaPMWlBD2zw9o8
         B5BSvGYSkjzneim6VrPKO7NgbLt7JIc8G1cUu3X90Dzgwhs81pyrPF0X4DwZnpQ8
         Jmq1PEhW0Dy+huY8WcqkvCVghTxUGiE844ULO6d6nbtKQN88q0L7O1kysTzsMME7
         h4lDPMlzlTxySI48h+zKPJNw8zsM8NW7yItaPN6oBT26hFs8Ik6dPLOHtzwB/Iy6
         eiMpPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgp+g7vI40njy0US68mMiAPeo3rDziXJY7
         CLYkO+xnIb2JQ7U8PLAwPBL+MD2tjQc9hnTsPEld9bvibau7E1JdOwM71TvpYsk7
         WsG+Ow1iYTtTc667DYJLvcF+/DzewDU9GM2+PLhNXT0dRLA9odxgPlULkDx212g9
         +ovnPKiYibnRyuw5+nG5PLeYaDwAUfM76U8UvMO1gDskm9U8GhjZPAFt0jxS+Z48
         Z8vWu/XHXLzL3C65ZSNWPAQJEjydRAY849kTOt/sxjyE10U8hm8NvF0UVTwJq1s8
         U3KPPCoCxDwmcJA8WsMSvIAifby1ASg8KacXPFN5kTrPEWU8+r2TOzJlfTwk/ak8
         9kvcO2qkkLyycaA83Aa7PM9XhboZnic8OiqzO62H5bsrcc08zaGNPEjUwzym+jg8
         41jvOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg4kVLPLGr/7vpHhy7ppn7POqRCD3xc0+8
         hu8PPI61/ztP9B88XbRkPKCmQj37egk9l3+wPPqo0bs28Iy86mkdvBqPKz2G/io8
         OEA9u3C8jLx/k6G7/9qYvKvyfrkqplM7S4ENPZGK/Dsj0pg8EqZuu+ub5juVyQe7
         BlOUO7MwZDzgalC7YNmZPKH1pTxJjhU8vfQauxn23DxvY1I8eiqQPGf7CT1nteo8
         Jd80vJPT4buM0XM8ZSNWPLNgbLsYNC88CFvQO+LhdjycB3o7gKCUvMxXDD03MIw8
         eXfZPHRqJj3kuuU8WQlTvAWIK7wLsKM8rIvAPMDUrjv+hII8DBYaPIVgrjx1Swa7
         frrjuUrdhzxNRO88CDIWPbSDID0L2Hk6mz4XPF2bJL1krjw9FnRQvF5c97tChOi7
         uQinPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgelvoPO8WgLzRB/+7df4MvMArILyiwBk8
         /7KQPM5AMT2c0J88NcMmvNv4RLwLrTe8bFgDvAdvhbve8i47h8RXPMqiqbosYDi6
         IxMmOmZ9uTuCkNO7b1A/PPAegrvEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwRT5+8IeoqvLIdWDgtgDw8Bu0FPSJDVTyYgo084PSTPLuF2Dy/9aI8
         Nyjou0phgrwL2WG86tF6u7NgbLs5+E08MhgYvLPHkjzpejU8u+xFPeSM1zw1+pI8
         rLO/PFRsCD2wrMY8hFqavOkdmLyuwWO8FyYnO5rNFLt0Wd08Fjevu97ivTwvY0I8
         4BchPeewqTxZ1n088KCOPNl40rvx7OO7tfz6O/N4Cj0tnYc8xnZfPO1/szx0Uw48
         RgPkOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+xX+PHFTdbx5YjC85OdlPGJqLj0l2wO9
         OByDPPbULT3aT8I8POt2O2pwiLpZIaI7xbU6PA+xJ7wUIhA9T21RPQOQV7wvKmS8
         x/gcvJGiB7zlF+W7CnjBuyGbRzwGmcY6dbIfuyUacTvaX405EqZuu/zqZbuVyQe7
         PSePPDQ3Iz0VfJk8oPc7PFNVyDv5uDs8TCEQPS8a0jzqxoo82gfPPPONDj2zw9o8
         97uYvEGZELwbv1m8msVvPLNgbLt+7p08OPG0u7gZwTzdaPA73pQUPcEB4zyel4s8
         EWfWPH108Tyj8MY8CzLIvGilUbz1PUW8MGTpO/u5Obt+/Pw8tRf9uZxFzzzIW3I8
         pv4mPTetyzxUNVw89U6VPM3Oc7u9+Lu7eL7wOn2QkzyXkrk88tguPJPT7zy/yck8
         ++2xuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgK6JiOmmz/LsN2/M7df4MvMArILyiwBk8
         CcK/Oli95DqAcGi7mQQ2vE5kWLzLI0a8qe2PvCBVlrvbhbo83DAKO+1PWrvsTEC7
         csHDu/gtHDwazN+7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryeZYG8jo2WvLeYaDwrzgO72rQIO7pwoLuMAqa7LIhKu+BPBjwVlwY8
         hVlVvAzQoDviIA276tF6u7NgbLu6wVM8ToEPOwF6ebu3Wa+7Xt4DvCj6XDstFco7
         F0sgPHMtkzxGEJ48AJJ2vBLCHTzYcxQ8AVKfu6d6nbsl9Zg8U7cKO2lLHTy929y7
         u/obvPjugTuJeZE7pUlDPFubBDvpBBg8H2k/u2MQuzuw7w68iNSkuv6XAbrEkyG8
         7MhZvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgU5rfPD9lO7xdeDm8QxToPO/8kjwwpLe5
         HKkAOwMKrDwI/XU8LkrOPPjqBD14UUY8ZZP4PMFuArx0ez28stM0O43mWTw6MSM7
         diV5uxWNHrzZQCM8ucoOvfjG0zw/nws9q3SkPNGOIz2POv08d8LGPOub5juVyQe7
         /dSgPEKg1js7+BK8PrrdPB7ahDx35U48ueqkPFp7tTyJTI88DoPRPJMvRj263L48
         c/ftu0HwXroMxHG7/qi/PBuVrzxzHP07J9AAvAqJpDxciyQ80evau7G5zzzOTjs8
         z9qZPPGh3Tx/7aw8tFiTvC6QVrxz7M48V3xJPFN5kTp8C5s8ipmcPBQkjjwqImE8
         MECHPNIRkjy9JGI8SgWwPDH3bTz09oM7P1duPMt9UjuJhcs893L5O1bAhTxK4RA9
         kAAGPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgp3LGOp0A/LuG0uA7u1crPGgvFT2xHQi9
         8PQEO0ZW8zpl0je790K6OKFgFrzi6XC74YwbPO2iT7zbml68drM4vIi/cj1SXJ08
         f0tTvNrqk7ySq1W86q0EO+7aJrzhOee7AAM4PKhs0bvb+r+7EqZuu/zqZbuVyQe7
         7T/Nu4HdLD0xAs08n//yO2KDtjy2ZV47elw4O9lza7u2lkE7gvLNOsKPyTss8qY8
         RSfyvE91Zrwzp6s74RwgvLNgbLtUIvw8EAOUPIUmJztXn+K6TQuqO94XmbtO/xU8
         igATPFI4pDzWjAs9qDoTvdQ0ijzaVEU86fArvKd6nbskJSM9P0CJPKdTEzwaaKq7
         Su6YO4e+hLv2DwG7aTZ0uw/8D7ymREu8BT0KPGaynzu/D8a7L4PjPDhDnTwsQAy8
         s3AWPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgNiYcO5/YBrxoIts79dbxPNro9zxPiAe9
         nuwSPBI+GzuaWg67I9iRPKsR8btKyB+7vqOoPGzWdrys36C8gJkuvJCvqT0LHwI8
         f7ZnvNFrpbz+Jle8euCqu7jWqrvhOee7GM2+PFXeGrvb+r+7EqZuu/zqZbuVyQe7
         7T/NuzvzUzyGs8w8qseXPGKDtjxBXYM7vDk0OwD1hbtfjZq4g89lusKPyTtVcy48
         5aNzvFoRVryL2Ow7UT0lvLNgbLsD2Oc7nfNiPFUMFjv2M+66Gn6NO/4CfrtfqNM7
         9P67O+H0oDyag8w8sj5vvGLR5zs+liY85yQrvKd6nbsCVbE8IbKxO9wa2TvsQaO7
         3gPLO9vLnbvZmgQ8WhTaOw/8D7ykTbm88CDvOq0VhTvK4Q68A7gzvHsHxruQPSy8
         sEnEPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgixE7vLlCJ7zDJqk8u1crPOXMIT0/yQa9
         caNpunB4iTvD1IO8mnv8PL96+7q1W9w8n6u7PCA0CD1nP4W8UbRdvD9xcLyoRIW8
         8x6Cu8O6nLxFLIw8QkUIvIGO07sODa+7hSXZPCUacTvb+r+7d8LGPPzqZbuVyQe7
         8IiGu/D3Oj0sDMM8wGS/PI8NAbuDzAg87MrhOwB21rw4Iwo83O4QOzYmNrsOWd07
         88/yu0pw0zyOtoe8/tsVvLNgbLtKGiU8GaS9O/avIDyWVZA8cqImPFUSEL2kt+E6
         OGhZu4oYcboQEFs7uEoHvHAvMzwhCfK7LdA0vKd6nbtvaiE8OxD4um9/Ert0akE8
         cEcaPGWK87wmlzI8NcOXOyeFFbwmV5I7vxkxPHeI0Dv4qcG8SsCZPLap8Dv3McO7
         KzhPPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgg9qVue8j8LsXdgM8DxiLuRREuDvCJJ68
         zCZ2O1KBWzj07HK7qPs9u7zvGLvFJl277t3bOijD0Tz19Te6vjurOxstsbsoUE+8
         O/4evFKa67skBfK76XvgOwl/ErwODa+7geKeu7gGt7nXptE7EqZuu/zqZbuVyQe7
         dfsJvDD+9DxFuSE8V0gOPN9nlTz1j7w7aPatuzFYIjrSYtg8/6G8PIvD5zz0Nh09
         VQivvOoomzsiCY086gA3ugQJEjzsw+o8/H6EPOtwujzOU+K62ciuvLkehDwVx6I8
         1FPCPGex/TwSzOw8Zx6jvIEVarot5r08O6DvOpCSKbv91N88UoNsPAGovDwplhy7
         u/gjvApZPDua6HI8PJSEPFksrzlyd/Q7kt/TOyHCq7xQGb48GdqAO7EiWTzGipi7
         aL/aPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgBZkJPCFmGbwpMTI7fs53PWgvFT1iBrW8
         CvEiPA5qHTy7rQ47jSXJPJwYODxaXw89hxsDPXWbKrxu7I28Vq5HvBsatruVqRG8
         tywmvKW9g7zcxl49OzUovVmFjDxszoo8j/gdPesloD2Y60k9EqZuu/zqZbuVyQe7
         ETgbO69lnTsh2Bs8uBfTPN9nlTx8vgg8+G3yO7gWlDupu9o7EhRJPKNgzzwm2cI8
         H8gOvYAEMrzvGQK82KmHu7NgbLtijuY8E5LQPIIMTTw5iCA7so8POwWslbo4RVw8
         kONtPBalzjzq9/I8ahwcvX9dcbwZsdU83F7au6MIALtjggc9iDC5PFDNdjzEAZI7
         Oum7O0GNAzzmguo5FgGsO6InMDpra4s8+VE7PDSsrDt31OC568eRPESIjjwSlRG8
         0xPTPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgS3TsOrQ2PTynOWK8df4MvMArILyiwBk8
         WfY0vGYmNLz4bNQ7l00nvOsWR7zQ7U+8cpSsvJuJw7t/kBM8Y+L3uv7/2rklAjE7
         M3c4u2H8MDw9PIi7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grx+0pK8GpWivOd+DL0J+Uq80vJRvMkzADye13S8+RbFvPzaP7wxJ2C8
         7mVqPAp64Lvjt047NH4vvLNgbLtlimy8mr1IvHzRuLx0CgA7PYZgO9sC37zMSOk6
         OgKfu1gcszvyvmo82ALQvFobcrs5PZS8+pFbu1FyvzvIELE8wbrzO7/VwLu1yE68
         qUNcvFrBJDy/fny8gxnUvISpK7wnKsm8LfAVvBJGDrwNuji6l2Anu4GkwburqUS6
         z/eYOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgekGKPHzgiLuSBCW8df4MvMArILyiwBk8
         RezFu6KsjztRohQ8WpUgvFk6SLxmNi68WK5lvPvJ7jt8AS87i3peuzKrCryMZ7O7
         gEj+u+J0vTs2SnE7i6o5PLaST7xbsw+8yOvtu7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GryZ1q075DdpvHOxJLy4lOC7lYusO6bdKjyLDH685+qXvPzaP7wxJ2C8
         7mVqPFRSijtIIwi8w10qvLNgbLtlimy8ftAKvAvbtrz1u2G7kQWjO1pftTu0Yds5
         mi3IuzQ+HLw3gKC7seDkO+E1dTwIm/a7KksZvKd6nbshIYC7X67GuwQf4rs3rQe8
         joGaO177PzxJaoK8zY6cvISpK7yzkFG8TIrxu9bCtzt4xgM8lw15vP61mryQPSy8
         DcGAvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgtJAcvKdI/bvUfIY8df4MvMArILyiwBk8
         LNYfuw4Wq7nU5j288wk8vPl8Prx2ji289S+qvEoEhbsOs5U8+r4Lux8ipLtP2Bc7
         d/w1O9r60DtvQwm8rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzMY5+8JwK6vCtGBTwrf5O743PYOsjwMLx0B/S7b271unOe3jz6TwE9
         ZMcbvW3QST08QIw7wzwJPLNgbLudV9o8lF/HPPmAlLvLBvy7JDGCOe1YNbwX2BO8
         3yIouzz/pDxYaqg8py7mvKnyVj0KLOi7TruQPMyBNzv6SoQ8Qi3lPGbr2bsBAKe7
         2FjVOY0A5ruWR5y7645FO5BTCjw2ZpQ862Dwu9eD/jqc1ky8FJKPu7Fiz7vXjxA6
         J9yePA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAggoX9PD6Fj7zsIwO8df4MvMArILyiwBk8
         zzYFvEPFxjx5Tnw7DDKVuuyQ9Dns87O6hmTIue+2pzyOIkW8cO4+vJWBPryhLmu8
         NOY2vPJ9VbxPl8c8vaN1O4GO07tL0lC5yENMOrS1Cbzb+r+7EqZuu/zqZbuVyQe7
         ykf/uhS8GryKIMk8z9q1OrBhJjy90xa8k8+/PK7xozscxdC670YMO5/OPLxXLli8
         7mVqPJRaljzwC4S86tF6u7NgbLs4Eae7AvwAPRJZSztZrUW8RGFdPFg/aTupr4C6
         YiKlOzzE9bvLbH267Ox8uqPVUzzOdza8/drAuad6nbsqR7U76y3YPCedWzt3px28
         VyXxO9ZurDs9C/s6unUHPKfcDzwya3w8anAUvIlC7Dx5YDE7Ff6/upLn7jqTNKO7
         GUIIPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfIDPPBbHabygIdm7df4MvMArILyiwBk8
         s+cavKPdlDzOdic7yyH2uwr5aTwdcNK5hF6IugHbNbyKT1Y6HKpWO+GbtTyQYV08
         RtsQu90lC7wBszS8tMCdOWdXgjwODa+7T2NUu7S1CbzXptE7EqZuu/zqZbuVyQe7
         7T/NuxS8GrwgtxU8zZygu6H1pTyhSgG8dfWWPOOMjDr03To8odQGPP8QEzv3g607
         van8u/z8W7zyIwE9h1hxO7NgbLtTiFI66WzNPAXmcTsTkh287ei6PFKLrzsfE846
         3SoWO33jjbs3gZI6L52Zuj/CJrybjB49Eq4jOqd6nbuDnz06DMXiPBuopbplpUu8
         E0iOPNJugDusnAm8RSb6uqInMDpzoVQ8hNBfOTpfCzxYQ9W69G6vPLz5kjyrqUS6
         v9QVPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgv1TUPBRQc7xWftW7df4MvMArILyiwBk8
         S0UZvJMUnjzd5Cg7KpkIvCvf3ztthhC7VesjvBhGOrxIRBe7dk07O46aCDwp7088
         nzh4O4aZ9LrfpKO7ITDVOx9X7Dtbsw+8vqYrvKhs0bvb+r+7EqZuu/zqZbuVyQe7
         8IiGuxS8Grx7rV+7Qvs0vKH1pTxoi9O7K3+QPDaKVDtwNDk8bJRJOzYmNrv3g607
         SHn6u/69XLzDKOM8XJaXuLNgbLv2aQg8G6ubPOzEsjrHkSG8t42yPMj/dzupObM4
         vb9HOnCCFbvBg70701anu0LQjLyPOjM9QlQOuqd6nbsvxeQ7qeOSPJJAZbtK2CC8
         vmV/PNrN6TtzQOi7owaau7m/GjvvWPo7j06nuFN3NzwyXJe7fLHLPDI8kzxgHVG7
         Nc0WPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgo97bO0XABrxPIEI7I4/hO/+XDjyinkU7
         R/oyvLGJzzu/7D+7eRG6PHHx4LvTjkc7ykKNPIEyyzzMzi28MNhdvEHTQTs4AwC7
         pCoGvAiWFLzNMZy7eXu6uu7aJrwODa+7I4aDPE452jrb+r+7EqZuu/zqZbuVyQe7
         dfsJvE/tgjx0yCe8omiZPGKDtjzS7R68cn3NO8WUxbqhUUw85tTnOyS/ITyU1cY8
         39qZvOOMAj1pXJS7/tsVvLNgbLt5Ock8NL6mPLh/MTxQ9xq8qj7NO4IExDtB/EE6
         q8biuvFWrzvTVYA898mLvBhzwjyBNe06gutFvKd6nbv1Ro48f+OYPCXovjpLg2y8
         5wO/O3Sh0Dp52Qu7qFR4OoSpK7xMNPY89A8YvHaB0zsXOv+7YGXkO3OqtTssQAy8
         UQkMPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgMmxDPNIqSbzVMDY79dbxPGgvFT3VAQm9
         gK6HOcxDhTxCKYS5CjcBPbOOEzzTbhE6tQ/QPIy3frx4NKa89rw/vNIcoDzfJ4Q9
         mXdGvHefo7wrzlu8dBi1vFmFjDwODa+7028uPbS1CbzXptE7EqZuu/zqZbuVyQe7
         gOAQPHsuhjybj9A8ljOvPGKDtjyUcMi61N9RPNV0tjvoXzU89DM8PO7Z2zvJiBY8
         +HTbu5cYabyqQHI9wPf9O7NgbLvP85K6vzHnPDRFTDwLLQi8g2CkPMATwTt0tJc7
         xVDmO4xcODrwEfI74yX6u+f8ZLpO3xI9HoEruad6nbtILQc8/IAdPVhbnzsMUCe8
         BD7CPB7B1juXonK7zcGAOtTSVzwTD5M8Xh0aO1LrGrwtz+s7NGHWu2DtijurqUS6
         RzUKPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/e5TumK58Ds4uei7XYS6O/+XDjx1hSK8
         ANkjvCAUILxP8JY7SZHBO27VPzsVW0883Hc7PAFVN7wOQKI92y8QvLaUdLz+LoW8
         mUlTPHLka7wuY2S7b2mRO7jWqrt0wG27UU4RvAdEQDzb+r+7EqZuu/zqZbuVyQe7
         YaFcOetIlDwrDyI7owYjPMfG1rzTTVy7UTt5u3tKJLyEYBc8QgRKO5hoDDwkOm48
         L/RqvKRBtzuuyYy8626XO+B1kj2rcko8xyNMPDDQmjtCv0+7F90eOEzNkrynrQa8
         d1VBvErUqrqe2Pk6DLDHu1gnmDqafYO80s6guxzHBT3K3JM7hF74OaJ1NbzqJgm8
         HIEqvKA7iTvWsQY8m/nUu1BCsbtLJwC7dV2Bu3bqcbtLDBa8FwTWuuypITpB/Rg8
         oarhPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgJ+lrO7QI5rphX6G6df4MvMArILyiwBk8
         FBJ5vD30STuqBD67CorSu2vEmTpPwXq7ZCL1u1pHFDwSGnu7Q9MvvGOUgLtAGGq7
         ls4UvCjhFrzbR2Y8TiESPO7aJrzhOee7T2NUu7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzgSAE8hbRtu3roZrz0N4a8CQyDO/bEgbur8S28p7psvEJ987sPXpG7
         hxuZOisZgzt9HAo8w10qvLNgbLuBxIc6qB9dOpXWNrwFIJS8AzOaOkCnGbtKMVO8
         /MFOvNAalLvd81i7mslQO6qHEDx1Ir67TF4QvKd6nbt3sRq7bitCPFkP+btnRIK8
         ZzhZuzJMgTvvoEC8x7pnvFWXILzIobM6Q/N8vMgk5jvm4g+8tXG8u3Gne7wSlRG8
         7FsQOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7BhtvMrZQbzqwsw8u1crPOqRCD1EHge9
         OSoyPG5r4TtJdOy8/TkkPXu4CTsOZys9eT2vPCc8fz3D2SS8ZpRPvInAdrzOtIa8
         xixrvMgLqrw+okq89PL5u4GO07vp/6E7c/PRO2MhgTzb+r+7EqZuu+ub5juVyQe7
         /dSgPBHDHj3zhss8aXG9PHOxJLwmKWU8VPMpPJdJGL24n+A8W9JSPK3injsyC4s8
         9DKXvJTfZzxQ6XQ8ZSNWPCVbPj3Lr6E8IXi7O3VVTjw9Mgs8hsc3PBLYEL3JxQY7
         85eXOqRME7svUMA4vwnEu26Fsjy20Ie6b7uhPNLaDT3NvFk7wk4Yuw7JN7tGLq08
         STd+PLf4QL3XV/W5mH0evGav87uQHXO8d63NuniwpTuUgZu8t5Z9PBm7YzyaILc8
         hm9iOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgznS0O9AmHbzjfLI7df4MvMArILyiwBk8
         iFWHvMZn3Tseeba7ld5AvBR1Tbwkh0+8lSW5vKftEDzHbHA8JcbUu1LxFrySJsy6
         mqLouwy+sDuCsMi7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxLhTm8Apy3vFNVyDuIM4+8Boj1O3y6yLsBYj68Qr+zvBYz4bvrEUO7
         YKp0O5qPQzxyNSu8w10qvLNgbLs3VAQ6XnLwu48vsbwF+GS8skKYO+aCDbzUCw28
         kthPvHy7zztCaEs8KRcvvF7Lkzw6Msm8mZ7uuqd6nbv+ghk8yy/iOwvtUrxWFou8
         kxrSOxmkMbvh7Na7VyqJvCeFFbwu3hY700+YvLyOATw6we+7uPSKvBwz7byQPSy8
         DZKHvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgnicOvDqNAbzK1oE8df4MvMArILyiwBk8
         vF5Iu9EDFDrpPzS8gCaxu/IGz7v9rB+8O+2cu90NLrzf54s6MJxZPVh50bkSizG8
         ucbEu6OWlrr+oLO7ehP3O07OMrsODa+7W5PTu6hs0bvb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryVdDs8TITWOvCVA7zcirA7zZjeOwCn0bzIjYk8YWNUPO7Z2zsyC4s8
         ajJJu5cfh7yV2LS8IM2SPNkSCz2gF4w8QxWsPC0NjDyTdFs7biMaPIIU9rxjsbU7
         xWpjO1K4Mzqi/As8KVahu6UGfrxYLY68F0WUPKfgGTza3zs8o6XHO1tF+DrHyrI8
         WYtxPFlwNr0vHuy6mCvgu58aUjthedw75yAZvCEjhzttnli85+y+tnKlxDu3wE47
         hsfaPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgvE5IOxlNLbys5Aw84I7UPOo3rDxab845
         UwSbO02HPTyMP5K7T+pHPQ3S9DufSzw9KIztPD73FLxzVoa8A5//uxQWrDun4cM8
         DpaTuZZ7g7wBmCM8eu3nvAX3WzwGcF08nEMhPXGPAj3XptE7EqZuu/zqZbuVyQe7
         8IiGu32CHDyGLI28CcLoPCtGBTzUmWw7k0chPN1dK7wFfLY87fEpPI8VRjosJXA6
         /wA9uu1YB7x45xG82MoouwQJEjx+5X+6ChMLPOBjKDxP2J47qVuOO3EkkrwzD007
         CEQCO3FJybupOr67t4VDO6KLebtZExO80hiFPPu5Obvm8iK7jIEbvDgbnrrfAiU8
         5lq7O7OTp7y9cIs8eN9mOhWGR7txkJs7np9MvOvyDzx6zh25YwNAu/WNEzwiZ9C4
         q+2Guw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgsDt+O0Me9Ltk15U7o3szPeVyxTwOAx28
         7Jm+ukkzijudxcm6qnCkPEge6zxQ4rI89bSxPGviL7svFWy8i8h2PHbT1zz2/bs7
         V5/3u93xZryp7Q282yjUvCGbRzzW5KY8GM2+PEnPCj1ZBss8EqZuu/zqZbuVyQe7
         gOAQPMPVjTt7H8o4s/GnPLeYaDxznIc7axWGuCxJ6TuFHLs8zRG/PJYfAz35uOY8
         PtSVvLwTvjw6Xjm8iL4dPLNgbLtLslY8xiEHPI2ssjwNWA081mSNvCNqiDzUpIg8
         bzq3PKp27jz8N5I800c2vMUOOzuF5Ss8h1v8O6d6nbt271U8Bn4fPCI3qjxm1vC7
         Iw4SvUD9lzzwfyo8Ig6QPOtbXTzFNU28zPRdPF7P6DqEy548Bvi/O/0fizzzBLI7
         am59PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgOBHauvipjrp/ayk7Uy+ZPd+t3jxN+oY6
         /beYOimGHbxf7Hk7ixVDPJdvrDwlR9E8kGPKPJxUk7u/tF+7e/N6u1ig1bvHtEm6
         ziFrO3XClLr7QFg8H9stvTfJHD2kmQQ91+fsPGMhgTzb+r+7EqZuuzGcST2VyQe7
         Wa9mPZEt5bP3HKi7QSuJPN9nlTy0LFO7CgPHu0uz6jqS7Tg87YyyPGddEj2/9aI8
         jETAu07r+7smzJw7cbetPLNgbLsjljI8ZL3duwwRjzwk0Bk5yEKcuyMquTqOlSs8
         tGVSPHrVXTzLsMI7bX/iu0nvE7wcVEY8n7UFPNJl8jqh5PE75Na4O+OsQDz5sLq7
         Ly4MvJc2gjs7NZw8kW6vPDZM3Tvsks06rD8SO+EmObq5bcK5XXxEOhSGSjuQtt65
         mtijOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgK9vJu7F2arsK9RQ8NlIRPeVyxTzP0Na8
         2HanPG7ul7znyIU6/1thPQjigD3pcnI9xPoHPTqzcbw3OGa8xQRXPW/sKj10J+S7
         B2ZQvPNum7wQVz28iBrlvOpScDwGcF08k6odPBdNfj1jtxc9d8LGPPzqZbuVyQe7
         O97VPIg34zsti6M87CwBPbeYaDy0VcU8zsCTvFojtjrEgO08qFPTPE/8GT1y57I8
         4OJuvDpYk7tA7xk8GHrMPNkSCz2ki7M7dwxBPLgywjzV9aM8W45rvJ8D8TvL68A8
         kGHEPP2GFD1GEJ482k7au2If/jrdg508TT8qPPz3STtoLp87OnY0PNaYrTzt/Qo9
         NTjYO31oqbxROJO6Xh/1OxWGR7vF+OQ8QbUePHuM97ycKtc8GFzqPPKy3zxIcPw8
         QKpOvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgE3TFO2yFGryqS547fs53PeqRCD15aVu8
         Zm4dPBdp+Du7W725+CcrPVVqgDq+uCQ8RnkSPUlf47sMKFS8f0eBu+nuzDwPQbU8
         8Sk5vBOcfrymOnm7aegEvXi9wrqh2Zg8t9knPYIf5Dx+0TA9EqZuu1ULkDyVyQe7
         fDDEPKqLfDtSdeY5YUD4PKH1pTwZmFY7ZNVtumHpoDtK38Y8DNfgPPLvFj1BrvI8
         7XW8vIKXNLwC+AI9CuZ0PLNgbLuHibw8j9FePF6A1zwWvF+7z3+wu52OVTs/x1M8
         WWSHPJ2CPTy4+i88Yv4lvEEVSLzq2NU8sMpCPMyBNzsDOk883UJzPJ4ogDw7cjG8
         T+K8upkaVzsZlAQ8y9ymPGpbijxOlSY7x9qUO/41kbtV79k7hGt+OaOwnztChOi7
         VxfiPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgpB+LPPgXIryxN4a7S5ouPeqRCD2hOhe7
         +id9O4ZoaDyRPAM8vZ32PHRCHj3s0vk8+cnaPBY+QrwqH468xTsuPJ9olzwwXe47
         +1jHOlVLXbxGSaI7JAcTvepScDxvhnk8ZhcUPXGPAj05Xsk9d8LGPPzqZbuVyQe7
         fZdXPFAjCzy3gdo7yte9PLeYaDwWsDW6inQ4O6k9QzzW2Zk8oi6yPJaBCz2zw9o8
         nLYQvEghSrz99oC6+d4iPLNgbLseqgo8T/2hu8Z5qjw87D87BGuGvM6TyzwHjMY8
         yGnLPMtcAj1L6ug8ycaNvN63fLxUpow7fZxcPMDUrjvLcK88gdB3Oz1+vTygKw28
         1CoKvaOxijygxoU7H6ZvPEmcNjzbRaC7HRwSPIGf4DtvXc48bLu3PHJq7Dw2I5c8
         qr0dOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgzyMru057r7t25QE8uMNQPdro9zzHFYG8
         /U8Fu4RzKDo1Yoq7XbZVPJPwxjzEREM9xmbtPFnHID0i0mq8+6PbuvFyuzpnYNe7
         tgpmvBAPlLxeW0a8aegEvR9X7DsqplM7PTYKPbhNXT0j0pg82KxVPeub5juVyQe7
         O97VPB3jnzsg86+7RTS3PN9nlTwXaBc8d9q1PA7IeTwvQ0U8l8nEPFzb3Tx8MiI9
         4csdvbnNKzzSZ367HRQ+O7NgbLtJnSo9sD6XPPkbvTxGlC88RgJNOqjZED1VHHc8
         hDC1PJL8jzy+tNk8LvPAvAbXuTusDGI8ZjGCO6d6nbuXpf48dFu8PJdWrTxpVsm4
         o+8yvb/G7zz8nVs8FJa+PH3n7Tvg3wG5w2ZnPHCH07vPUg89KaViuz+/BzyOhdi7
         9ircPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgk8BWPMkERTwO18S8I4/hO9ro9zzk5dO8
         oONbPIpvA70JZjc9hD/bu6obBjqE+Ww8OsYgO5LcQbxDCmG86dTAOnUEkDwWtsU8
         okL9O5VMNrxzCSK8WeTJO4GO07t0wG27T2NUu7S1CbzZO008EqZuu/zqZbuVyQe7
         dfsJvPD3Oj28RNO5LCARO6H1pTyby1Q8Wyw/vLEmKT33Gkk6Y5g3PGkuPTxM4Lo8
         2vC8vJWejrzx/6M8T5jDOrNgbLvfSgg9FeynPKuHLTywZ6Y77pRPvKMFEz3/MV48
         RzqnPGV/AD18S+08DPJrvAZdp7xWReM8rGZAPKxe2Dvf9qQ8QCdQPJ95ljz5Rf87
         wvXgPFrGljxf+sE8Fe/6PMcNgjw8gNE5bXg+PFa9JL2r6Ek9IO0rvDh1oLnGipi7
         QYboPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgC29fPD91CLwv0zy7BgFHPdro9zzKXxM7
         Pu0LPQ3afjwgSrc8+PRFPCb3Cz2bJM09Q27PPLnDbDlGE8m7ZSJIPACzpjzvSxK8
         Ozv0u1qod7wzJ+M6CK0Yvc9Q8jypB4w9WbKQPMMgojwj0pg8d8LGPFULkDyVyQe7
         /PJ6PJhxszsdD3q8Xeq9PHOxJLx+Sd88VSQHPQ5rvrtIG1q78oGBO2ML6DvCSu07
         ao4UvOq4Q7zr4+C7Q+66u7NgbLttZ5k8Tkyju1LxlTsKRL08GSkbPaFNj7x4vw07
         CZYaO3dEJTxgt8Y7OwWZOfK2Rbw9IGy8xDXou6d6nbugPiU838XRvH10rrpIfcA8
         EZ+KPNkpT71hiXi82PyPvGwgJryn3Zm8G8GfPNpEQD1hEKA8GSoUu2j/GzyOhdi7
         +/z0Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgtZB0uCq967v01/s7QxToPN+t3jygiaW8
         JtflPKAysrtLwoY5AkYYPTutCT1H1Uo9cBQBPQodtLogDYe84GsRvOEdMbw2J4S8
         /BOfPPBmYj2tS567RbyKvB9X7DsGmcY6EOB5PMMgojzZO008OvyjPfzqZbuVyQe7
         /dSgPIipQjzsx1k8XRT0PCtGBTwJi348pPKFvKBJcbqGSto8v6ipPAIhoDwMBJM8
         P0gfvA7l6bt9dLE8iL4dPLNgbLsMC0E8FcEZOz2eoTx0Xmk86eFDvM99LbzU0Ck8
         T88aPMv/WDw+BT88NbLuuwLxzrv05Vs8GEYpO6d6nbvZ5DA8bfPhu9ZM6DsmeN88
         VlEWPKrYBr0XXL+7iM0tvGwgJrxQWVO89Z7du6wz/rxoV148j0NNPBknvTzZdMQ8
         BRsOvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgbS0CPRbBULzj+WG8QxToPOqRCD0J4Le7
         0dQ7PHmnCD14nNA89FDkPBfICz2Axm08CuzhPLH7jDsFFCG8v7spO/Mq3ztiXUu8
         tVoYu0kr+LunMCk8bMDqvOpScDwL8LQ8GM2+PMMgojyY60k9d8LGPOub5juVyQe7
         vIKyPCHlfDyufya8rODLPLBhJjzYvQw8GnKcPJqZ7jx44mU8Pg7mPAl3KD35uOY8
         zy6ovByO1bum2SC8HlaePAQJEjzURsY86C8+O2EG0jy3BR08W2PnPJp82jz8GtM8
         UjMAPTzBOT02jwk9qtLGvEWR7Lti7g28qBI/PFN5kTpAed88TRrEuplr+DzJNG88
         4WsjPY7L5jwMkBg8OsiyPPzt3DrUzkA8M1HjuqtTjryLB6M8KAKYPIs34TxqeYw8
         e+gsOQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgUdk8PYlXGbxPP/O8EaVVPeo3rDwNk+S7
         mrxfO8I7/DzNlAk9wv6ZPI++Grl0mN88VdjjPMhkL7yikB68++/mO8JoWzwDIyQ8
         Wno5PHoM4LpqFRm8SgtzvUuzljx2io89kopcPWfNbT31nIo9d8LGPOub5juVyQe7
         PSePPLz6sTqFzfO5tiHNPLBhJjw+JFW5OHQCPfySAz33Y3Q86qz5PB1KbD2Ho/48
         h8hxvGMuA7xoEfa7xhi9PAQJEjxTLxQ8mXZFvDB81Dwr/bo7bCAAPT3f3zyDsfc8
         izQMPcoPQz24wA89WSPkvPsmU7yKjDO8lW9PPPu5ObuMhPU8dAziuknBBT0odPQ7
         mtgkPSgBAT1Iw8Y85RQFPVLShDx2kri56OaYu+zjozzI60Q8ShCgPIQ43Tz0+yg8
         TJ7quw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgyAA5O/j5JDs4Dae7acGjPN+t3jzRLm+8
         mpYLvPa3kbvBEYo7kcspO3xgTDwGnTk7gC7/O3WGIrz6tlO8vGekuiUA3btOIzY9
         FN8lPGb5XLwTOiO8mw/Yu4pfZDu9LNo7c/PRO6hEHzzZO008EqZuu/zqZbuVyQe7
         8IiGu+tIlDzOPx88PmABPB7ahDxPJBG8RerRuwaBjTtN5806OzcgPGGlgTy63L48
         9tewvPtx5jtjDiA7X85Ru7NgbLueOrY8bCUJPJ79GzzQJde6pHXNvA8ovDygAmo8
         7P6dPMLpmjyuBKM8+D+NvBLJJrtriQ88i2CvO6d6nbsqZJE8VliXPJuqkjza+IS7
         QiI+vSSK2Dwe/Ng7K/iZPH4DsTvEnh68/oimOFawGLoMBAA8L8wPPHNGdTxPlp06
         pCbEPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+0NHPLnX/btSORK7Ht0+POqRCD3+QOq8
         VSKGuz6u9zvw6W87l2cpu5R+F7zvejY8gVPZOSmFOD1klwS8G1lQvPa7abygBkS8
         hAfsu0Qm77stByW8LAxfO4GO07tbsw+8c/PRO7S1CbzaX405EqZuu/zqZbuVyQe7
         7T/Nu8UlEz2wnoo8HThoOd9nlTyMNii79rbDO83wmDuL6CE8hSZpPOiT+zyHOhk9
         X0givWq5Ozx8uL87X85Ru7NgbLvNff48Fd3HPIfhUDxBspu7kJKivM9HoDwcjBg8
         Kp2APNFASjzce288pgF2vE33DrsaRTQ8HstEO6d6nbur83k8pjyLPIItdzxRHhW8
         Pwl5vIetQjyaNHE6pX8oPLm/GjtNQ+k7/cLAO1VbF7wFjJo8L7+jO4bJLzyTNKO7
         IEYHPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgL7HFOy7RAbxdTVM7hY8HPdro9zwal7u8
         UqTiu35btjs7xgW7i2KVPEzQrbvIt1k7mp+XPOFpNz2uEkG8JOFmvFrjtLtP9/+7
         CO1ovKDWpLy6B7S7C5ETvLjWqrtL0lC5/Ta4PKhEHzzXptE7EqZuu/zqZbuVyQe7
         7T/Nux6FNDyT+jC6xb6cPKH1pTzWWM+7TkYKPKwViTqrAWU82uVXPAIhoDxS+Z48
         PinvvAULPD2QaEu8fmymu7NgbLtfM/M8gV50PKpldzwOwgO8eJCbu1+6pTuhliU8
         10FkPHbxlzzvOqU8Yl2wvOI2iDyP5Ew8pR73uqd6nbtpfLw8cLthPPe2ejzRPUG8
         LXNKuq20mjtxSVM79IU0PEXp3bqjN5Q8tmc/u270mjvBD7O6fGuGPHcePDxgHVG7
         TXJSPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgb4r8O1W7G7vwaIa7uMNQPeXMIT2mgtC8
         hotLPKYa/ruazII8fTL+O0/W5TyNUik9p8PhPMKlXrxC6a68jwRQvMM0Qj3xFxQ9
         ilhVvIaUobyk8jO8q50RvU7OMru9LNo7kopcPVXeGrvaX405EqZuu+ub5juVyQe7
         mx6bPaEZBjz08KM8WOVyPKH1pTwOB0o8s+sEvA991Tw7xMm6Yj0kPBgKujy/9aI8
         Mj8rvDMYArwKqfo8xhi9PLNgbLvJWYU7WYyUPLmjijuR0/47yQaovCk6CD2vAPE7
         wT2MPFU22TzW4MU8gDduvAboB7zZ9KM8FOiMPM7QijmcfJE8FcGJPBL/Yjzsyf47
         y1DEu/BSnTw55B88HEPHPCMymDzShaI78rVAPELTDr3geUc9Jr1LvOB+37vdhsi7
         xuO0PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgizkNO0eKo7tsxGE79dbxPOVyxTwa3gS9
         5NQ2urFvarq/tu05nSj2PPdHEDyp5IE7RonnPJzENLpurIO857ovvHUDcLwaMYq8
         CHFVvLV3W7wA5mE9j0MXvRRrvzycWUE8028uPdGOIz3aX4052KxVPfzqZbuVyQe7
         /PJ6PH2JGzzKJr084gi/PLBhJjysumW7zVyBu/WFNLqLJi88f7pBPOBPBjyjgR48
         PTWavCb6jrtUaYW8N9MzO7NgbLuBRBE8QURzPCUjOzx8W327HNQxvKG/pzoL6WM8
         E0eFPIbTjjyfNJw8s4OavNcbErxn+5a8CpjVOqd6nbt/l588jFlJOtm4djx+D4g6
         MouzuVhBi7tn1xE8X5YVPIxJe7YNcls8nKE8unBuSbtlzOC7lhBEPHzUezzyxQ47
         KZ/APA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgswAJOxW2Abx1dtg7BgFHPeXMIT3+ehK8
         lvjsO5Tg8TqPZg27/wo8PNfDtzr24I07BWm/PDSl87inJ5u8hcZjvG/j4zunej49
         jJcDvESFmbxuvBW8dBi1vEpG/LtL0lC5u2tmPVXeGrsj0pg8EqZuu/zqZbuVyQe7
         ykf/uokiEjwTcxM8itOVPKH1pTzkLfE7LI9kvOaniTx0mGE8xHObPESg/jyzw9o8
         62Wcu1BiIryWwy09N9MzO9kSCz34KvQ71gSyPIeEhjxZoWO6IU3KvDjasTyEvZM8
         6+y7PDBj8jxCkLM8vFkmvF03C7uyqa48rl3bO8DUrjt0+Uo896pwPO03qDwWPYi4
         LoUIvIYYQjsWAf48+/zjPK0VvDsP95k5MCIqPLabH73HMzY9sSEKvKKJHbsUjIi7
         VLniPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+vZMPObki7sK2cu7df4MvMArILyiwBk8
         jGjiu7U6ZDvz1Lw76WCEuynhALxSGkw7pssYuth8wTwFPT67ezlZvHDDI7ytZkC8
         2xZVvNxT5buukS48m3RIO7aST7zEySu8AAM4PKhs0bvXptE7EqZuu/zqZbuVyQe7
         dfsJvBS8Gry9Z5Y8lqkaO7IdWDhFoAW8zj6NOxSvbDsYRNS77cheu0Q6GLyvbhC8
         hIW8ubgThDz3DES8fmymu7NgbLusxJM6v7HeO0DkK7vIxjm8179kOjUVbriv0BC8
         pL6aux/Xm7sEgwa6v0uEukpg8zwAo428mtC2O6d6nbvbhJE7OwKHPH3IpLtUhxu8
         l9iKO9U0yDtt8aO7Fhylu5TB/rvRSss4GAz1u4chsboA+J87/+bbuwd+D7ryxQ47
         yvjsOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVLe+O8MKIrzpDLQ7df4MvMArILyiwBk8
         mUOHvFEV6Ttiq7y78Z5AvJoCUbxnAUy8fZKzvINywjtJ9Dk8q5qlu3FIELwtmle7
         1FW2u0V6ETzdiGG7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Gry4Hgi80TKvvLIdWDhig4i89FfjO/ikSrtcACK82EONvPzaP7wxJ2C8
         7mVqPFiYPjzB5mi8UT0lvLNgbLtlimy8ITffOPcqe7wsuMK72jhwOyt0BTrY3AI6
         8t2Ku+hRyLv4P4W7IdqEO0j6FjxEEoG8gDiru6d6nbsIxRe7J6ArPFMNmbrIBoa8
         LTndO91HWThlGg28IlBXvCeFFbyODHc8v6+QvOY/sTtlnZC7laI7vNkjobz46Ra8
         EbkRuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgbvgLPL5WIjssYCO8df4MvMArILyiwBk8
         ueEavCCxUbvmo7s7thAhuu6rLLv9uY67h/42O0zheTz/zla8nKhCvBECYLwWJV68
         eFHnu2GuNztm+ac8JusNvOpScDycWUE8k6odPKhs0bvb+r+7EqZuu/zqZbuVyQe7
         ykf/uhS8GryxA448c7LXOytGBTyMNBi8TtTlurnXcDv0BqC7px9KO/zaP7wxJ2C8
         7mVqPEHZIjxYroO8/FRIO7NgbLtlimy8YTJKPCnVpDuLnDi8otK/OWJcvjgqZRa8
         Ziunu+qpfbv/opG7GEFhO8bVuTy7oqK8xCDNO6d6nbvQa6q7llpsPLMKurs1ige8
         0tQPu7DbETxn0Ne70voDOhbkMDtpeyQ8/04PvMt7jTuoy1M7KLMOvFGxB7xG6wa8
         oYymOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgu21zPCK7t7trcN+7df4MvMArILyiwBk8
         9RUrvOHDwjtEEhs7ZDy5O4l7LbyQ0nQ78huiOnQK7Tx1dk68Ey1OvK4eZ7ydN4C8
         SZFGvIN6drwhk6Y8nD4pOs4AgzrEySu8XX4QPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         8IiGuxS8GryjUsk8M4LLO7eYaDyUqFe8lAyuO4fsAjsJoOq73n5DvPzaP7wxJ2C8
         7mVqPOSn9DsxWNe7jbsQvLNgbLtlimy8/k7lOC4QIbz2CmS8/gjbOx5tpDtmzWC7
         7ZLZu0rZuLsxHZS7AQ3nOygzMzwRJmK8spL4u6d6nbsBXfe7LsyuO0TogLtJKH28
         ForeueW7Xjss6fq79qodvPhyCrz0gIG6AVBLvIGf4DsRPqc67JDlu7UTd7yQPSy8
         s4+qOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgPjOtO70DE7zbNKM7df4MvMArILyiwBk8
         No2DvBXy2zufCKu79mdBvMXpUbwHdES8vK68vHGpKTsHag08A09QvC5xA7wmap67
         bSYBvGZs/DyqK5K7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grzk/va75bqtvLeYaDw/iIW8v37bOwb7MbvSXR28P5KTvPzaP7wxJ2C8
         7mVqPBiUHTxmyye84RwgvLNgbLtlimy83bfFu36uebzbymi8jWEiPCA3wTuD7R+7
         eK/Ku8xOMLvN8w46IiDLOQYuDjxzmFC8HNsRvKd6nbs6jl+6MsYGPGDdUru/CYu8
         8rmLO6xx1jiYM0a86/ycvD4OG7zfi/O7/HiFvHZZ/js57nS728n+u/GalLyQPSy8
         nDStug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgBlezO3n4HbycL7U7df4MvMArILyiwBk8
         cF+FvCrQ6Tseeba7V109vEXgTbx/iEe81Wi3vKEyXDstP607ZjozvKAzJLwC3UQ6
         fW7Mu8AAmzyd9cy6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwzdBS8bI+rvB7ahDximYK8TvLyO/FqHbvrbwi8rbOUvPzaP7wxJ2C8
         7mVqPKJWUDyAQWS8UT0lvLNgbLtlimy8A41hOl2WeLz6JEy8tpc0PD0spjv/QwI7
         RuOEu7GniDnJq8s7SmO1u177zjsSpyy5+scavKd6nbtejsw72WM6PDQ+nLqFVoi8
         712mO6aFgjma3DC8taWXvCeFFbxE7di7ln13vHZZ/jtrk4e79B4eu05EbLyq6Ca8
         YMEJvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgILQjPHof6Lv+I4y6df4MvMArILyiwBk8
         u18tvKeayDuGcXG5pP57u2slhDzrd7G7mPoeO/YZNLzj8FS8kdMovNPdebsg92A7
         iWHYu/NLnLuhCwI9Y1vju4pfZDtvhnk8AAM4PKhs0bvb+r+7EqZuu/zqZbuVyQe7
         ykf/uhS8GrxuCgI7JxCLOx7ahDyrMia81zAtuzkidDo5biM81VOYPIJDAzyPoI07
         213yukNDNrwXGPS7rvCrOwQJEjztRw08fwrzu3hShjwNiAK8BtHAu9awjDv/PGs8
         mCmJPLtJjDwiDYQ8Ju1bvCrnZLylHl88pWFduqM48roN+w08xh5JO6SnhDxyTeq7
         qUVUvNdfKTukEeA8uyy8PPLMjzuhg0G7mwrWukIIAzuE+kC6FEGzPKcFyDyrqUS6
         d3rVuQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAghVmLPDnnh7s7aie8df4MvMArILyiwBk8
         ONXAuyJrlDvlaxY8XlQ0vBPWVrwlFUG8p5iPvEwUIbsh9Zc8KjE6OpoX7Ltn+v27
         ogETurU2Yzx375W7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzUQ4i8GMKUvN9nlTwtuPi7aribO3fBxzv6Rjm8uX5hvPzaP7wxJ2C8
         7mVqPF+hJTxeJxe84RwgvLNgbLtlimy8IRlQvOXGR7xv6gi8KfpTO1IO7Lm5/BY6
         Wyz1umkzgDv8fuw7rfzCu0GgyDyjGRy8TXSAOad6nbuGJSQ71s6OPBeZ1bqkhxK8
         TJ6DO1p95zs0qBe8W7MhvOLpBLw2yyW78maFO6vmsjs7TdQ61rKiPBstPjzEkyG8
         HL1RPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgazWTPJrzYryMtkK6df4MvMArILyiwBk8
         gPFevBzQQDy/7D+7Foi7uo7eXztuTbO7HWtmu1XsmzzPXUe8pztQvDGlaby7qGG8
         33wvvDlQPbwZ+Nw8N7WcO7aST7xbsw+84EvsO+ltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Gry4xLw8VfYpO6H1pTwZLyK8ZWF1PDDGyTktqNM7Ym8VumX7pDtVcy48
         RtUCvKpxIjyydhA72Moou7NgbLvPcAE8f2s3PP7UszrjQUO8EGiGPCLOiDsECIg7
         wlsWu9ovNTtC8Qw8tLj0uyR8mjt1Agk8e9ENvKd6nbtbcuQ7lhGNPK2Xqbpfl1K8
         81CUPOUifzs17BS7/EfLu7m/GjuuTos827Hau5vY5DuQE1i7kXePPM93CzxChOi7
         MQYQPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgoNkSPYPpkbzzIEO8u1crPOVyxTw0kgW9
         0Xsqu94wBj3rAy48unkWPH/pkzwoPDE8+NiiO5J0ajzUD4m8tAtDvIhFSrwYfEC8
         VBo9vHCjUbxATgU9C90xOwl/ErzhOee7XX4QPOltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvIfn6DxXm6U8nrkmPKH1pTwHxpS7HhW2PMYIpzuZUJM8x1pvPL11lTwfwN48
         uiHgvDW5FTw+pjk8mo7/urNgbLvBc8E8iev2PLVujTwz70u8SZmVPL1DazvHnks7
         ZRo6u83xBTtvG+o7onrLu/2CczuWAws8rNwMvKd6nbtaNas7nhiWPG0oFbssiRu8
         hAzZPJrhADz+ndg77vnHO8ssXTtwUhs9kQ85OlRT3zvPO3S5ryrnPCybxjx4iai7
         bda6PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg8p2yvHwLarz92wo9u1crPOo3rDyd9wW9
         3dy2PBkwiTx54WW9utptPOO3pzupmuE86rRYPHtwW7w7LLA7MkHrPRSnZry262+8
         RMpXvP5YmLyPpU68N7WcO4GO07sODa+7T2NUu0452jrZO008EqZuu/zqZbuVyQe7
         dfsJvKiyzDxNLsU8PYNyPIIdpbz6fII87itzPM4fRr1epCk8lPrZO+03hjyfB488
         eQmmvCY5PLxgf4e8GzXfO+B1kj2tcmo8IvP/O324KjucVy88WrWKPOcOQ70isdO7
         JJL/u6HC+joYsZI7jOoVvHNpB7zB0H686BUSu6cpLj11vvQ769ubu+m5ZbzpsaM8
         ZyC2PI0tb71J0ly8zUWQvGwgJrx3i5+8OuWpOtMgCDucmJK8qpJpO00tizsnUh48
         pBsgPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg5aIAvX6xXbwfYik9df4MvMArILyiwBk8
         LZaDvCXisDv5PEG8hLdEvHYrQ7zRJEq8RkzIvMESU7vImi4898tOugiZFrsLLAm7
         vrsHvHouszwwc+K7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Gryw96a8LYznvMCPlLx2KpK8IobOO9RoR7x835C8TE8AvfzaP7wxJ2C8
         7mVqPPt1WbtA7Ti6NH4vvLNgbLtlimy8nu8IvQyXHr0iG2q8sHyvO+JuOrxS6EW8
         R5+DvFeXlrub6365MX3ZuwmyU7y0h5283ucLvEz0ADyT+ek75+w1O2vdgryEiom8
         UdnXOw0nEbwRXFq8zPKyvCeFFbylSla8lySZvOUe2TvXaEe8CteMvBPi+7yQPSy8
         0/HNvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgPCPju5g5CbzYQHM8u1crPOqDczxcLAi9
         CFJ2u0zqCztItiW8i9sru00objoLyPK74cePu+J/U7zngVq8xXw6vPInuD1bQi28
         ouBOvF81ebxiQ0u8LAxfOwl/EryYzfq6Bpu3O6hs0bvb+r+7EqZuu/zqZbuVyQe7
         dfsJvOtIlDxZWsg8s+yCulNVyDtbO067woRrOvhnOLyhGrO7DfSgu9nnajzm/Jo8
         ZNAOvbBkXLwjany8Ji/Fu7NgbLvxkao8+KKrPGNAu7sLMKa7TrDWuX9DPLz+wbO7
         eppou7Eesjzzp8o87AkcveBlhLz5toi80XHnOqd6nbvOOMk8bneOPBTg27vi8iK7
         UwhuunRLAbxRNtE5FEr1O9+WhzzW64Q8Cb6Lu6DfvTnqwUm8MkFRvKQDoLyq6Ca8
         l8MWvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2VMgvC2S87v8hoU8df4MvMArILyiwBk8
         QpsauwH0e7oWTTi8wRI8vK3TRLz7nTK8HBuyvAT1oLvcL0Y8+sJgOzIabbtO/E46
         HVoUu1Q7bzwvcw68rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grw6bJW8mZTIvDZ9RzzRU3S7SshwOsyONrxXOQC89fb+u8KPyTtuzs48
         Z4HyvL0gAD3Go4K8mo7/urNgbLujHwQ9UH+LPDVyMrz+7RC8kXvgOn9BMrxqH7G7
         nqK3ut9ilDwSofY8cpzzvH3a3zx0zZe8jJN8O1N5kTpigOU8ph7ePL2iX7tUqYG7
         HhCDuFyD7LspfbG7sTI0uihRczt5x2Y8w1ISvIBPaztcwkC8paCnuru1S7v3McO7
         oXxdPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/xUfvKkz+7u9BIc8df4MvMArILyiwBk8
         RbAdu+WwGLrhFz+8PpQ7vF0wSrwUEjK8afqrvJn/g7trSYQ8GhTCN3iz7bt+cPq5
         bfxiu7YgYDxc4627rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryzRay8pEfMvDZ9RzxBDYG7JasUOrbYOrxIhDK8lFwkvE0ZdzyHo/48
         CcnyvM0scjwEmlK8w10qvLNgbLu1btg8grJ6PH22P7xyS++7/c5nOifzNbwwIAS8
         t1jYu8rhhTypU9M8H+LQvO9/RzxNV4q8Ylicu6d6nbsAKbo8yRxYPINPBry46pa7
         umHSOT0Q67vwM9S71upuuiEwprtfWo08BNwdvHPgazvYm0a8vHIEuyIBqLvePhy8
         w8RIPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgtgaGvHKQRLsrRY08WNIXPP+XDjxxdRG8
         amrpuW4hFbzpIR282/a2PJ1nCT2yNik9n/KqPMlmjLvA1la7Wb7dPP1A0Dr8Azm8
         SeGYur/Tmbx3RTQ8RbyKvC8PqzzW5KY82bNsPCUacTsj0pg8EqZuu/zqZbuVyQe7
         8IiGuw5PTjzbdhi8jkivPLBhJjxImt05rem4u2VjLbztW4I89diAPGKWxDqjgR48
         KUB9vLSYNbuWpYQ6J1F8ObNgbLt7WJ88GgtmO9g3ljyEyF87fV4Vu438Grx16NU8
         P6amPGyC8zvkhyI84O0evOhDCrx4+ag8aEShuvu5Obtuilo8bD+COr9LsTzxIE88
         8P/CO+uudrwou+c8zwiFPFBCsbt9nWA8wEcTvLcnG7wc4lC7u/OIultEMjwzo7e6
         rVxCvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2NICu7ERSrp/DiY7VXmGPOVyxTyYRwe8
         jrhOu8Tt/7vGoQ875mJhPHMnizyz/kE7lZJhPIeTxzuqbNW74NTDuuYYLj3I0H68
         pxAhvMhYgLxwe8G7QkUIvE7OMruh2Zg8c/PROxOhkTzb+r+7EqZuu/zqZbuVyQe7
         YaFcOboHnzxU0He7YfOBPB7ahDwczZi73NAnvI6STzvtHZM7xIBgPC4vwzwA0so8
         5Sr0uxvGuTvrkI27J1F8ObNgbLsVh2U8sgEgvAsJVDzxmAk8vGbhvMohtTwrUyI8
         pSeFPJQ2LzzD1E88kv0JvDjzM7xldso8ez0NPJrNFLuWVSc8Yxh/PJe2YDxm1Cq8
         21PgvAZIUjxuBRk7N2VdPHQIRzsKIgS7NowVPD8O2bwfCAY9jAlHu9OsnTuTc0a7
         kQ7SOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAghLTiOyIWDbv582+7jzMWPd+t3jx14fa7
         KMjxuuMQO7s/3No7TAKHPCJnbDzXSfA8pL23PGMByLn69J+7jaCvu2ZbDTq4WkS7
         PVTYu6aAKLyxR5E8zfvWvCGbRzxszoo8WMwQPdKLujvXptE7d8LGPFULkDyVyQe7
         fZdXPLVMAjzy9CO8oh+cPN9nlTy1GGi7/yRDvE1agTz7GpA88jiIPNtfSTyWT1Y8
         MEKru766Oby2DZ03wPf9O7NgbLtE/sk8fmiXOwnRiDzJ4ba6p/uUvII+kDxv7p88
         SceFPFfc9zs8Xl08gsgcvMXjd7wmyGA8C97VO6d6nbtXs7I83QEVPFdfgzyOYky8
         sU4tvILtyjvdXDU7rwxRPMssXTuRP5e72HDAO9VIh7zqT688CFx7PNyBuzvFGnG7
         w0ZpPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg5LrTPESPGLzTCEq8WNIXPOo3rDyHdwW9
         6RMpvDwaXzwvonU7Kel1PPlfvDu/UcI83FzRPEI0bLvJRJ68IElavP30fLwgRYq8
         ZR9YvHGQWLxDLX89YRaFvIpfZDvW5KY8xgqrPMMgojzb+r+7EqZuu/zqZbuVyQe7
         8IiGu5KA3zwu28g8hgK2PLIdWDjBv2w6iMPuO4hzmbvYNx08nopyPI8VRjqPoI07
         F0oXvH32B7zmDnS86gA3urNgbLsZQwg8sn1uO78AgzzwdAw7H+5lOtzwe7tklaO6
         1tCYO0dSC7y7Y+O7SwlsOzFKL7zK83K6nrw7u6d6nbshsAe7wP8gvMsFhDtMlFo8
         /f11PDdcwbxF2aQ8hwIePEGlsDqadSI7X7ouvHOgR7zPCRg86CiyOGk+ITwhrNw7
         4TE3Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgzrEevKqxy7lxJg88acGjPN+t3jy8ZgS9
         ffCGPJVo0bxkZno7UXA6PTlohT1bbJQ9PZkCPQwnc7zPH4C8EhIgvG9jZrz82mu8
         89Wgur8kxD2C7ou62yjUvGdXgjxvhnk8mIPPOj8Ndj2POv08d8LGPPzqZbuVyQe7
         nEoOPetIlDz/2LY8kgoAPVNVyDtO2Z48mXSWvGU/8bv2/148yB2DPIDLJDxYEoM8
         hbW8vEqUObzXDuy7wzwJPLNgbLtM5Mo8T7uVPPBchTzZabI8vmAPvPDwmbwNPow6
         fk+mO6TY5LpGJi66YvlNuxXJVryaCIE7rtlbO/u5ObvUPLA7pLIsu6iApzpI6uE8
         oZN3Oyxv/byxJrm7lBQKvEXp3bocZES8myYmPH5Cd7yMQJS7TatrPOtspTy8rrw7
         6itePA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/Tq1u/PMjLvTmRg84I7UPOVyxTxrOEK8
         hURwO/6Z8Lu6guO6azlqPUZzEz3yIB09jysYPcjmAz1E8QS8kziiu66CmjuGDVq8
         XthKvGgYmbzZuWO7S5G9vIpfZDucWUE8FFUAPXGPAj3aX405d8LGPK9v5jyVyQe7
         ykf/uleiOzydrZg7DEcMPbeYaDwjxeG73Oo8vMU16jsCGIo8NmGHPFCRVTwvbDY8
         dCsdvPy4J7uKw467clEfO7NgbLtzCrE8NLl0u7f2gjw+5xw7nT2qvGNeazwLVQw9
         PRLbPH7bozxfTZ88YnePvOtsWLvput47QzCKO6P6YboW9MQ89PgGPKzJ2zw/c0e8
         RN/UvOu8RDzMGbm7b65dO31UvLuBlnG8BbHOOqjcCbzkDlU8M8EePQOW+jyqqQM8
         oPRCOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg5vUVuiCkELuVvDk7I4/hO+qDczzUYsG8
         rynquayGBLy+1Ik7kIkoPROjlzybp2g8wDfZPHIBS7ytpWy8Zhvau7xzIrwXJle8
         LJV6PYYw4zyBopm708PMu+pScDwqplM7T2NUu2dDYTzaX405EqZuu/zqZbuVyQe7
         BlOUO8JbyDw4f2c8v2zYPB7ahDy4xDA8SfAjvLkHxDs87zk9zkADPbuF2Dyzw9o8
         2vK0vFG5c7yNKxa7CuZ0PBuVrzwUbfM8+yPqO2RN7TyfLCs8wZ3ZvLz2yDz1C7w8
         nx6jPI97WTwNPAw8YSKZu9EOfbxD8Y48NJIDPFN5kTqthkA8qTQjPI4RlDx42vu5
         OBFlvOn00zutEgE9BTrrPMd/oDz2TTE8kQiIPHhY9ryVshk9/bBsPEldRzwhrNw7
         +qUoPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg5QcCPSpygLycYS68XYS6O+qDczy31Ae9
         6+Xcu2I2wzwgANg7PEmGOiuKdbv80Ew8YN6hO6sMTLzF9+k7gqWsPaOQJrz2KRC8
         HsIKvP4sVrwSZDK86UiUuyE9tTzhOee7dbIfu0452jraX405EqZuu/zqZbuVyQe7
         BlOUO5KA3zwygrg8+zpUO9n0xLuvjd67P/zkPL6pTjzFX0y5d82mOyFHQzwkOm48
         Wk7bvC0hdLxkMQ+8L4E8PLNgbLv6OYQ8dIYiPG8J2Dq7HBu8zNAWPVn4hTxhFwy8
         dJo4u5fJXLv4P4W7P2IxOs1XDbwKtxq8IuvKuqd6nbsUpje7YYsEvD5WubvYXCa8
         ApHLPGBl0DvIhGa8Id1lvEXp3bpiJkG8vfDuu6ml3jysEok8xeKvO/xdqDyJoHM8
         Se3kOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg5wMfPWlyTbxcUKS8df4MvMArILyiwBk8
         xvgfvB/jmjzFIf47dvQFO/CV1Ts4UJ669IdkPB0sPLynQ3y8dYxcvMMHWrx+1IW8
         g7YovLEEXzzlr0w9Zuu3vFmFjDxszoo8hSXZPJGK/Dvb+r+7d8LGPPzqZbuVyQe7
         /zs0PBS8GrxY5Ks8Uh5KPEkehjs5dP27u63cPMkuVzw9ucO7pqjTuvzaP7wxJ2C8
         7mVqPMeMx7sfYC+8D4vWurNgbLtlimy8+9PwujYlBbpmYzC87u8PPZZfaTwjRhq8
         h7S6uke1n7uwncq7+O79OoftybszxVW8kZOXO6d6nbu5GXK7NY8Ou/QDKbtx4Nq7
         xe/yPHTRnjwKwXW7uAapO8O6hDuN6o85b+wJvF0/+TwHeMI70TIDvMThrbvVoWM8
         2GuVOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgGEwSPdl5hrzwgFm8df4MvMArILyiwBk8
         6kfru++ByTy+TOY72t3EO6zlXjxSwWC5/OghPKCnXrzm0pi84B5TvEskZryxHne8
         HDctvC/fkD20K6s8of1cvGdXgjwL8LQ82PPPt3Kgsjzb+r+7EqZuu/zqZbuVyQe7
         gOAQPBS8GrzJpbc8k/5HPFNVyDuPsA+8+g/gPCv9FDydoc67wCUnu/zaP7wxJ2C8
         7mVqPLAICrw/+zG8h1hxO7NgbLtlimy88oznOppIArtNjzC8A3MRPb3XXzzTfjy8
         uyZ8uzIaA7zTnRW8NGHPOysPvLstYTO8RAILPKd6nbupDNa7FpuwuzNfzLtLQu+7
         a2fjPEZMljyWKKm7XtoAOykeMrqF8Gm7Xtvguw6kCT2fcuk7rfc2vOvfFbzyH788
         4n+bug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgo8LqPGxWiLyfRuS7df4MvMArILyiwBk8
         KHAavC8IqjyhSww7leqVu8AeJbtNUp27KQyIO/+yNLxHJTK8aEbwu/qscLug1NY8
         qhIRPbHW9LuhUDC8GzWTvC8PqzwGmcY6NgPWutKLujvXptE72KxVPeub5juVyQe7
         bAWFPRS8GryFKI48Yu4EuDZ9RzyiGE28w3qmPB0VFztZVA68HyzkOvzaP7wxJ2C8
         7mVqPD30hbxAMLo8bkBqPbNgbLtlimy8/ZLRO/9EtrthUW68jKHjPHDl8DskD1a8
         zKRku1J0fLx8gpS8WHGkPJeOQbzbEYU4+DWzPKd6nbtqs6W8MJYPu6/G2bsp35S8
         SqgePPA0EDoesjO8gTgfu1o9G7tbSC85wYsjvGLF0zxokSs76P1DvAnmMrv2aZo9
         gidIvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCi1RPGHZNbwYlVM6u1crPNro9zy85wa9
         frZ1PDw5kzzjouk7DSMEPdhCzzxe1yc77HqMPAuFerwaK5m8xxg8vNkjXbxnc7M9
         benmu7NUmLyCelm8bjpAurjWqrsODa+7c/PROwdEQDzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu6KoED1x/Mo8yUemPGKDtjyO/kQ8vOuhPPZ84TutJYQ82HooPAlngDtKQWY8
         UbTvvHcFZrxOOY89xZSaOrNgbLuyBtc8uIr7PFT1QTyUsKk6T8XkPFBOUDz64MU7
         y5X8OzicDDzvplk8U4evvKxHkbvvag49yz7/OqM48rpg2p08QmqTPK/gwjv39aS7
         ogcMPclRRzwhDPG7XBAGuzu7nTycjog8Bk/LPBDZvTtfL6A6wHnhOzHhzjssQAy8
         Km/uPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgukUGvBuOFzuVYZY7VXmGPN+t3jwEpLG8
         FxXFu9c8M7wmUXw6/JXGO2yx6juc+NY7M2klPCbRlDzn8t+7iWWWO6huHzuCiwC8
         azoTvKd3c7wmvU66ZHQ1vGdXgjwL8LQ8c/PRO0452jrb+r+7EqZuu/zqZbuVyQe7
         ykf/uliFtDx84DM8ghFDPB7ahDwl/HS7sTf4u+vPxbopK3E8KnWVPBVW7Dzm/Jo8
         +6EZvDYfjjzBmgS84LbzO7NgbLvEKsM8Y0y9u0QEmTw5FJI6szQbvIUAmjuvHfk8
         TL2wPEZ7vTwI2908yC7dvEbPODxo7588mtC2O6P6Ybr84gY9+vSOPHRnsjybYoQ7
         T0RNu5XSfLuv4jc9hgb6PM9XhbrcVHs8MXewOwiLS7xOxjU8In4XPGAmeTz+Hdc8
         nv8nPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfui5PKos9ruu7Ty8JfLyu5Zr27uiwBk8
         ldQTvMlRHDwtMdk70e6Muxb9OLwhd3S7/RxAPMGZjbtgGC68r2cLPEMtS7uGyBC8
         8NK0PK5fdDuMC+06LMBAvFjjHjycWUE8dbIfu3Kgsjxjtxc92KxVPfzqZbuVyQe7
         gOAQPPD3Oj29LHe8dU2uOx7ahDzUTJ27F8WiOxzBETwsZUA8woDUPDjXED1BrvI8
         ij2evLsxoLt+iW27qkewPAQJEjyk+/08imUcuyCJpTw7jIg8ZwqGvAjKjTzHwto7
         YjkuPLl9djzKSiE8myKWu2qbhLwPKKY8a024O6aZpTsGHS48KZgNPLVgATxyYTc8
         aztKPAU0l7oM8LQ8dQ/HPDu7nTyw93o86f4VPDKX9bwgchE9PtNDOsF9lzuLGSQ7
         JXWHOQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgeGGJO+jWFbwf/cc7acGjPOo3rDxwTee7
         4Xp7PFUcpDvP8oi6yMrIPBxpF7wF/7C6mJiaPNDox7pJd6K8hgZIvIrIVrw6WX09
         s/3Hu90uObxT5Tm8EGZGvEpG/LsGmcY6IqADPZGK/DvaX405EqZuu/zqZbuVyQe7
         7T/Nuy9aXTxn7Rg7E4KoPCURxzyME6s7k+SMO/XRm7rPMMA8sJGGPOshsDx8MiI9
         bWgUvahXyTvyPIU9is0nvLNgbLujoSM9N7CcPLcZojzmsyk7JF+ZuyGnDTx7/nk8
         SICgPHYLCT23oD89N+E8vadXzDv2n1o9I/bsO6WupLo4X1U9qlrSPKiVoTz0tWm7
         SDqBu9OQPTwgFWU8p7GrPK0VvDuoZOs7CotKPCzu0zvgNfu6crtLPWz02TzePhy8
         NAKaPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgIuuCvJufKLxpAco8df4MvMArILyiwBk8
         idEsu414Wzsa0KK8bkAgvIXYCbwdWjC54wkjvI5IHbwCjNe7TdS/u/dhaDxD4M88
         E6Mau8cJ9btA3vy7kJi+O07OMruYzfq6FIqEu6hs0bvb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwsBIA8fWv+u7BhJjxm8sy7w1axO1ylobysBYW7IFWROvzaP7wxJ2C8
         7mVqPNHsoDu3i4w86rDZu7NgbLtlimy8TdscvKfIiTsCkmK6Cr1eO6shbryGNUY8
         6l5RPO+U7LpWK7q6Za6kO+/b0juOOJo8aIuEu6d6nbs3RII6ZQ3iu5kVgTzS/d+7
         +AyMO+3oZbytmVy769eRO31UvLsgP9e6vZrUu55wtjuqVqi8/j5bOstUAzuTNKO7
         m6FOvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZL+Ju3qe4LqV/bE7hY8HPeXMIT1n1r68
         hrylPIVDwrwllRA8y6dnPWOleD1FsEs9Pw0WPfKedLwrf4S8MD80vMZib7xDcPK7
         VJ6oPVFF5zyMUDm8UGbwvFmFjDyh2Zg8Ny9FPE+Giz1ZBss87CMLPvzqZbuVyQe7
         BArbO3jxgDwAzJY80uANPTZ9RzwPpmk8UURjvP/sxzmlHfQ8RqbIPOBPBjyWT1Y8
         S6aIvG5qDzvr6qA8vWA3PLNgbLucFiU8zLKNPDumyzwVMrc89SEsvKDGKjv4XZE8
         ZUWZPCjRIzxt4Os7gw0du2oDELygWgU9vzpKPPu5Obt8s907PWx0PDA5mTyb2hM9
         PzjMOzbhF7xQEig8LZYIPIqgsboB9JU8/TT5uywhgrwg4oU7+SdhO4zGljyAdbw8
         VBKDvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+O6nuzE+rbtfGiQ8u1crPOqRCD1LIAa9
         dVuHO22BorvJupe7ApVLPDiKAT0AqtM8RZjAPFBYHz1SuHm8UC0FvLf4MLyQfmC8
         a085vA55lbys4Ls7ZHQ1vIpfZDt0wG27WbKQPJGK/DvZO008d8LGPPzqZbuVyQe7
         BArbOxHDHj1t4sA8113CPLeYaDzu05c83pCZu0aiJbwEktQ8WQ7GPL11lTxuzs48
         HIXEuyE+9Tv1wSw8VrPKO7NgbLtW2q486AgNPCYGzDxDBYQ8aIw/vEUetTtDh6E8
         rkiTPI4yUzwP7kg8FxGruzZ+WrqEPOs8po0jPKP6YboVY1E8qFaGPKYNjjxw+hI9
         gM3LO2awgLykO7c7apDaOyEwprtI1ZQ871i8O2jGerw8HUw8Yq26PP6V8DwqNwo9
         1EsrvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgSDpvPOFnYjz48968HPG+uv+XDjzIIAi9
         ZwiHPBIwF73kvFY9A70QvK/+6LtZoTa8YLITOz/CdLyNE4W8/zrHuwIz6TzQzT49
         uvQovHFDkLws1l+8/5s3uwX3Wzy9LNo7BkNZurS1Cbzb+r+7EqZuu/zqZbuVyQe7
         YaFcOfD3Oj2QYaA8f0kYO6H1pTyFQkA8We3lvC1eIj2o0g68trSiOmML6DskOm48
         C2ZkvIYRF7x2SPA8XJaXuLNgbLs6wLQ8FeJOPESiGrmj0807auT5vD/DBj06w/U7
         OENkPF3jUzzGmYA8faaEvNCCHbxYz5c8GBn3O6d6nbsYDqU8ssuHPMvYTTwsY0a7
         MHzgu7jrojuY4BE8QDOIPDZM3TsHbEM8jiiFPFEVKr2To2Q9qEdhvK6qTLzePhy8
         9LBcPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgngRfu7Mv/TmzFh475OdlPNro9zwrfs+8
         /XaquycPAbybdfI6D66IPM14Rjy96lS5Ps2PPGd5yjxa+Wa6kaKGu5qpn7vQwIW8
         MvlRvJ1RHrzBSpc7np+svB9X7DuqEd88I4aDPDGf9DzaX405EqZuu/zqZbuVyQe7
         /zs0PHtr5zxmcns8dPuWPLeYaDxTG9w7Dmqqu2r3Hbt3eQU9DvuTPNP8pjyU1cY8
         8rmavIVIWLljf028KguXu7NgbLt+lp48WT7WO09mnjxWSD48aH6xvKHbcTxtnS48
         /LlyPCBKCjwsqS88I9hwvLeElLwoT2Y8/TpeO6d6nbvQq7A8/rGHPN2dWjxmH988
         KCL5Oq2Em7yLsOc8kbKBPNl40rv65oE8W/voO6ehgLwjwok8HQOauxF8aDuYIhG7
         vTc4PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgS9NCt03CCLwOUBE8jzMWPdro9zwiClW8
         Ug6qPAwtDjpG9jS7zmtrPSUCsDw9TC09O/oePZcR2rrrH8+74yYVOvh6c7xV2om8
         S3kDPLAiRTwdKJg8E93IvI7nmjvILAk8M2PFPOANVT3XptE7EqZuu/zqZbuVyQe7
         fZdXPHINGjy2re07H7gQPR7ahDyzy1o8uzBRu+z0vboMGJg9hdMvPQpRDz2eSgc9
         x0nxvJoKtTzlEIO8a/8nPAQJEjwF4tE8KKtsPIK+JT00/548YAqZvJ+NhjxhQg89
         poOxPAZfazwnK0o8fhYTvPKcu7u37cE8GEYpO6P6YbpEF1o8Ja+1PE4MrTzoYys8
         HREJOnAJ/ruwmYo9IYQJPSEwpruyCeE8Z/QKPIt8orx2Ae88VwMDPfVf5Tz0+yg8
         uNKDOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgnxY1ugBnhrtfGqI7uMNQPeqRCD3bEe67
         QB0Iu3A1Y7uTqqK5GvtzO6zagDzk7T88qy6qPFcZprukWky8xoCoO5jVWTn4P7u6
         9FzfO3njcrwPMoI8E93IvI7nmjtA+8I8M2PFPDGf9Dwj0pg8d8LGPPzqZbuVyQe7
         /zs0PNX9wzsfqnW87Q6OPN9nlTzoRXw7PuiSvOeynTwgdME6t71APKolejxS+Z48
         votgvFnEbLxJfAs8dCJjOrNgbLu2oQw9352EuxvKNTwMSog70xj4vFjE5DyfYQ08
         BlF+PE3KUTxZxVw8BvNwvL9Plry+b6w8ZjGCO6MIALu9h7k8uhZaPCEtSTyMd8O7
         XQB2vINx3TvDJhc8PKVDPCkeMrp+9IO7PXN2PPjqKr3opVg9cSXdu6gfmjrzgvi7
         cmB7PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXgc8vM4VAbwtTpU8Ht0+POo3rDwXuga9
         9MLyO7zLO7sW+lq8+DhJPUn2xDwRGYc9vKXdPFd1erw6Cae8gJdgvNpld7zHI4u8
         H29gvNkXLD3I6DY9sWJ7u7jWqrt0wG27UU4RvIAOND3b+r+7EqZuu/zqZbuVyQe7
         PSePPBcbvDz/Pso8VfffPNK9grvRIx48UOarOuGRsrw2amk8YtyyO0bSkLqPoI07
         TtlyvGYXCLxIIJO8B3DPu7NgbLt1YyY8vssxPDxE3DuG3jo80U48OxZO4byCyyW6
         4CGdu0v90bvquXG7HxzGOkUf1bvAWiC8tBwRvKd6nbsm7y+7d+4PvKbGv7uDPb46
         8mCdupqZQ7yVv/07fNqnOwiL3bs/jFk85BbYPK0RCDw8Chy9xYrUO4dMNbvEkyG8
         dV9nuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgK1xKuy+CkbutZfE7u1crPOVyxTy3KAa9
         y19tutMgZrutb/m6dFVbPX5fODzeavc8EarrPAqqfryVEqy8x65UvLebnrocAag9
         SMj6u9GprLzRB1u8MZVzvHSHCjzILAk8q3SkPAdEQDzb+r+7d8LGPOub5juVyQe7
         YaFcOYfn6Dx228k80orvPFNVyDtGNAY8ufwwOJC2L7xLgp48G/M/PDYmNrurdb07
         TB7yuwNlmrzEml492KmHu7NgbLsT+hE8CWXHPFuvcTy3Uhg8wawdu8zmFbzvM8c7
         9NGQOgD377sZ0We7vRjJOj1/qry0dgA9bnEHvKP6YbpW2kG6JaRXPHK8XDuq6nq8
         Fzi/u/IrsDvmdzy8tRjbuyeFFbxTxuS64VUtPYQZ8Dtr7Oe8vqoqvKIW57osx1u7
         nA2tPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg9ldyPGJ5ILyA4Be7df4MvMArILyiwBk8
         th1tvKZIEjxtp0+70uYXvEuBJbx3a/u7KaXDuno+DbyxZou8Z2lZvFp+ebzc5ny8
         P+MpvKTtxjwz7yw9wl4uPAl/ErzhOee7h3oevOltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryIJMs8EuhZPCtGBTx0ep87F7mZO+E4/Lswxp48AeeHPHB4XjrWK348
         QqGNvE2nl7zE4R27jbsQvLNgbLtlIr482+DaPDr9pTzPRyc8WFafu9itx7uWcGc8
         rMniO+J8GbvBczA72v3eur66qbz8WNM8wjHSu6WupLobKqI7N82WPKM5HTwSDWO8
         oLINvOLv1zunJr+74JHLu+BbI7wUV7S6NTa7PLsJ7zs80oy8aYswPU1Wsjzzgvi7
         GKHaPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgPpcqu7RuAbwgBy48u1crPOqRCD0KRwW9
         s7HPPBd/ubsu57e7XcGKPZrTCD2gjAg9t5H8PD4jXryRtp28Q+5PvFo5LLym4nK8
         IfdDvLK+JLwXo4U9FTt5vD7hoDzILAk8mUKdO3GPAj3b+r+7EqZuu/zqZbuVyQe7
         BArbOxHDHj24tMM8tuT/PLBhJjx1r608PO4yvLpYmrsjOhM9cg7LPMKPyTuWT1Y8
         FhqVvFhZzLvNbPi5sCOCPLNgbLtD48I8iBOoPAqgxjzaZpk8/t5svMHn5rtdZRA9
         3YfHPJ54tjz8Yog8gCEhvEwiJLxiUGS7jQl/PPz3STuM1jQ8afKIusbrpjy1X7Y8
         klL+ux8ghrzQxVU8Tm04PNsnxztsqRI8a4OhPKoZt7tCFLG7LM1fPQsvHT2aILc8
         8wVDPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgzoOmO4+9EbuijAO7uMNQPeo3rDy/y4M7
         1EInPEmbAby+o0w8XLcQPWdoHz22LlE96kgePbYb3rt86Pw7GqQrPH+PCzvnpM66
         QGJhuTrBmrtR+Yu5pnEsver03TxN83Q9bVtSPNKf0zyzBWM92KxVPUUAkD3EFe09
         fCEXPetLzjrklpS8/8PsPN9nlTwGxUM8OtYgvAF1mDxHVDs9uoIAPWchIz0m2cI8
         NKDMu5FdwjtfWNA6L4E8POB1kj28UcY7LuWhO/5F5DzlCJc72TpbvE2OPjzA9Aw9
         GETIPPYcvDymspY8obttvGkT/btTvoc8DTs7O76m2TyXKp087F4rPIcNxjw6fiQ8
         DANTu9votLpQfXs9Z1UGPX8Zs7kPSVY8jjHPO5GG9bs+RSg8xZahO9tgIDyOhdi7
         DJTCPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg9RQkPCrCH7vZRMW7klHePOqDczz5Ktg7
         lNnfukT/6br9kBg8flG5PDyL4jwbbd08cpvUPKLYpDwRggS8J9+1u+i38bv16D88
         7sqROsvljLybWBy8WL66vFafwztA+8I8dUiXPHGPAj2POv08d8LGPPzqZbuVyQe7
         BArbOwfsqzt/sIS8wqS6PN9nlTz40UE7w0KkvAhA3DzfYXg8QBu6PLoj0Dyq5bQ8
         zNxOvAh5BDwnw6A7zGuDPLNgbLtjKbk8vOovux/loDxp5Tw8c8+wvEmE5DzDRFo8
         fxCWPJL8jzzyvmo8YQ8YvJj68LuGwdM8tFoAPPAP6zux5ok8ZyBsPEcXbzxe2JG6
         Co4RvDtZrjyyvj88fWrRPLxJUjydWjw7UQxrPNjkNr17XVM9R7Hku506xLq3wE47
         z9KTOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgIwd/PGO6U7xE37A5u1crPOXMIT09bwi9
         FVn7ubBqljxcvew6EeMNPZwvMDyt71W4iAmpPLrod7wdI6C8BqpHvPC4XD1U6AE9
         VOo9vBnkmrytElO86UiUu7jWqrtbsw+8M2PFPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         8IiGu/D3Oj1xfs88UJW1PGKDtjzemqe6rb9pPLkRATnJI8A8bd1kPAZ3wzty57I8
         J2q3vA2gYryHNDs8ioeturNgbLuLi+k8uAJ3PC2ocDxeEo67MnnHPM385TtUA5Y8
         d2D/O19ggjvvplk8pzlOvLm5ZLw5i4M8tu6Ru1N5kTrcnaM8+ICiPCJrCzzQcT+8
         R92cPAzxljtQFwu8CQMGuykeMrqTtDU80rguPO1wnDvnRqC7VmEIPeVoojwsQAy8
         suFPPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAggGawPI4u/rv3VSi8KcpyOlKwJjuZn1u7
         gFwkvBMjHDyPqJw75p9Wu3fBHbxJA7y6GJd+PNOS/bv14Ma77CIwO/FzwzvZFv26
         XOiEPNpvozu4YWy7GLL7vD7hoDwUKPs8PhyKPKhEHzwdRLA92KxVPfzqZbuVyQe7
         ujn5POtIlDwXcFm8Ep8GPB7ahDy2oho8LbODuu1dRDvyhgM9yPD3PKwuNj12Qw89
         cbqjvP06PLwTCqE7+7rWPLNgbLuRK7g85r4ZO/Ay2TwVvZQ83+cVvCZfDDz1UEE8
         2forPIp8LTxX8a077UzdutPChrx9f/Q8pA3WO1A35jv7SqA77A0gPAjJBTwM4AA9
         AJ3eO1BfpLwEYUc8UKSMOlBCsbsSUdC6zT1DPCHK8Lz72x89zgEjO9HAIDxxpEM8
         bjogPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZCatO7rFD7wKXpw7df4MvMArILyiwBk8
         V3qFvLIG2Tu3La27+ws+vHMeRryZi0m8omKqvFoxkzxlQT88VWdCvJ/WULx+Xi28
         w+Pou7lmcjvpzBm6yDNhPNI2O7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxBLtU77DF6vKH1pTxi4Iy83tc8PMDx9LtMemG8EK9EvPzaP7wxJ2C8
         7mVqPAMhHD234Xe8jbsQvLNgbLtlimy87epqPJGaNryVqI+8PJTrPMUgm7tmMHC8
         c4aQu1J0fLx8gpS8WHGkPHgBbTyaiT487YdLuqd6nbtqs6W8IfCgO+Ka87uZ+oy8
         iow0PEFf3rtvXni8MblVvPhyCrwmtzg8YlGIvCOBbTypTLi7tDEHvLV277uOhdi7
         xpB8Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfcZUOt6zILzHIR88u1crPO/8kjw+Rgi9
         lEppPB7nzzsYO+S7qMrCPWCAXjwzMog8wf8NPdXqgz2PQSu8g29mvJr5e7z8EYy8
         N3ZxvEH/qLywm1G8If2Iu7jWqrsGmcY6FIqEuwjOTD3b+r+7EqZuu/zqZbuVyQe7
         7T/Nu8l9sDw/u848A6IPPXroZryQOpA8pZDTOo2XnrvdzwM9dn4KPFHDHbssJXA6
         SI/2u5rmwTzifIO8HJsLvLNgbLuNmjs8asa9O5Cs9jtUAbE8S5EKvDVmFDop/m47
         ZdMQvOcTIbwc8gy8BkblO7cSNLt8C128o/48vKd6nbtwC/S7Ci+gvN2SL7wCXfk8
         DurkOWxw67oM57486YjcOw/8D7zfAK47dxNIPMq7Drv65nq71XL/PGIg3jvEkyG8
         2ZECuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgM2UYvP3ZQLzb1Kc8I4/hO+VyxTw6uge9
         UuYNPX0JADy9qAy90ZuFPP4owjqwjoA8aZOqPI5xfD1HkVe8pY9QvErXZbxJVoC8
         iZ9mvC12krxkG1S8AAGoO+7aJrxbsw+8T2NUu2MhgTzb+r+7EqZuu/zqZbuVyQe7
         dfsJvLdAGD3wH808h2TAPFNVyDsrAsE8EIEgPFyV5Lyv0jo8KDwDPK0avbmPoI07
         x9SHvF6B2Tz7KOA7JVBmu7NgbLvmQIw8Vz0UPI78DzyHt7E8BHsAPL9dkrzgni88
         Q30HPOeFZLvLbH26aEyJu8pOCTz22b88Ym5Xuqd6nbuehV87Hv9ZPJ36HDzmofc8
         OwoEPBndo7yUWAY86VcMPHOqXbsurK08/zXAPDD+BTzplK682S/EPAR4dDz9BW05
         9S+pPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgeCsFvHJ+Nrvw4CI8ot1YOxREuDvxaTy8
         EVQJu/Oq6bvWzYG7swhNOvfv7Dy5Eas8VMk0PLuEFDxH3yy73dCGO4eUOjsMV9k7
         vIYXvKOfQbxM29i7rMypvC8PqzwyQyU8ao/SPE452jpZBss8EqZuu/zqZbuVyQe7
         ETgbO+tIlDwDgo68BSMiPB7ahDx58ZO65s0YOpswJLzSh7s6jgqYPDn0bTx2PP07
         1X+8uhLSqjwQUoG7wzwJPLNgbLsFYgA8fTtjvEwlgjwOass76q4YvGc6Njuk6ek7
         2/93PELuyTvKSiE81UdEvNNHmzuVVI48WjkvO6d6nbs6Op8826dfPA35dDxEPka6
         pvf5OoDhBLyyxtg7p1aIPFksrzl41446uBwdPIsD27wFuOw8LEaJuz2ZIjw+Tk48
         RjJOPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgygxBuxyMqrtP/AM8L8zKPGgvFT3Jm8e6
         n8GituUKTrtdOU67wG+cOsFioTrxTno7ID2kPLeYDDwtK1u8YsufOrgnvTtKTBa7
         67s9u2kQlrsckQq6zfvWvAX3WzzW5KY8ao/SPGdDYTwj0pg8EqZuu69v5jyVyQe7
         /dSgPCBnpDy0fLW8MFeKPN9nlTxysQQ7L96evHW5ijzWhZq7z0VAPH9TRjz8MnY8
         BEKdvGRO8bqy0Ys8AoWRPLNgbLvfYPM8F+DVumy9Kjxdc5g7djR9vO2TTDyo1xo8
         qWBxPHj20zvbwQk8LJAjvM8DHDw0DZo8Z5/rO9Jl8jp77Ho8FK6ZPG9fcjylU0Y7
         sabfu3Dc5rp/YAQ9cYrSPIZchDp1/F07+/g9PNF26bzJNgU9zBk7vNNJ5LpkzBu7
         uOryPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgPfcmOp90KrrCoxU59dbxPOo3rDxrKTm7
         reBCOz3nIbzeCtI70zpZPMPqzTyCcic9m62PPGrNEbxAdk285PLuuySmkTyZI7o8
         0q+nupyruburv8y7b0OCvBRrvzy9LNo7XX4QPOltj7vXptE7EqZuu1ULkDyVyQe7
         O97VPD2p/jtiCz88oOKLPN9nlTyaWo27xKjPu3sOTjyZHEs8l/bBPPKzJz1xKis9
         +4DmvNVn9zvnZCm6dKWWPLNgbLtMquY8rkCkPH6ipTxOHNy7zPkNu1cDrzth0Ac8
         VKhqPPzxhDwARbI8XEaHvAG1xjvmKci7qCoDOqd6nbtbQ6s8ozlNPLGLfjx0a1u8
         dHWlOrYQjjs0D6s7+/KRPHjKBDwAQeA7b1IGPA2ZervCaeE7mrqdPGFsujxPlp06
         JVKtPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZ9+oO43jE7wMyKg7u1crPOo3rDw86Qi9
         kSq3PBp2oDtp0NY6mDuvPLuVMbwXOQu7SMGBPKMhe7z2JZq8TJH7uscSyT31zmW8
         p/U/vAmxoLz3pVO8C5ETvM4AgzpL0lC54qCxPJGK/Dvb+r+7EqZuu/zqZbuVyQe7
         dfsJvKiyzDydX8w84wmgPCURxzy24Sg8DECtOzaAGrvE/J88kBekPEa21DzjPxM9
         vroIvfrLqbrUnDC8y/Hju7NgbLtH3Qo9RIisPO3ivDy1boa63lw9u118CjzesVA8
         KyWKPFXI1zwhtRQ9rrPuvOIUJjwxsaC7Ff6lOqd6nbs0HA09dpvFPPa1lDwqiSe7
         1Zrfu9A5OzxHh5g8Ld7ZPBhuaDxPn7k8bf6uPIshvjuduRK6DhPsPKndwjzGipi7
         ZubLPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2azNO0JwE7zsMYg7df4MvMArILyiwBk8
         6iPoPKWgtTuUIp07uZ4avEpFRbyIHyu8KGQ5vJy6FrwurcC7I2uOPO6xfLuQVqE8
         BzvUOu0oMbq/zyG8/+dVPAl/ErzEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxkDbi6vRFIvCURxzz9leI8/NLSO8iOpjsqG5o6AOc6O7g5XDvWK348
         d2dKvCKWdbyCxII8is0nvLNgbLvmRos8fpmvO2J4Rjsd8XQ524MOPPVJHzzonCs8
         9RuSPJ8ApDznOtA8EAyCvMOxLLyGMJc8i2CvO6d6nbueYrQ8dPksPJXFZDy0GAo8
         LocAvIzchTyFB8887AkGPdsnxzuI+4U7hF3tPE4m2ztXKnE7NupjvMONgbyQPSy8
         tvQbvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgndXKO78nFbzOR447df4MvMArILyiwBk8
         kW/mPHVmwjv11Y47ySYnvNOCO7z4vje8O8lgvB4YoLuVTIu7vsWWO3liZztA1xU8
         wFjmOwrAVrpc1gK8yDNhPNI2O7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryOmwu80qlJvCURxzzuer081icdPM46iTtLvZ88ssVFPFKBEjwfwN48
         8o51vNGi/LuQEYc8is0nvLNgbLuk0ew8zMRxO8gwUTyuoAC75GhtPMxHCDzcOO07
         89CCPK1UdTwZuJo8WqUNvDvRM7xNsbE8qKZzO6d6nbuYemk8NeEQPF6JLjxQAWo7
         T0SQO9BWQzxaJaY82bLAPPLMjzvXbBS7HzrcPGK6Azxk31I7yoy0Ozi7n7qQPSy8
         yuLEOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgJvznuyiugTrz+aQ7fQnBPOo3rDz7uuu7
         ZSk+vEV/NLtAfDS7GHTBOdqjqzvdwac5t1RBPJySAjyAPPq7epCEPGmBKjtrit67
         b9Pou8dvFLx46ku6PWTAvCE9tTxA+8I8oLvfPCUacTvb+r+7d8LGPPzqZbuVyQe7
         ETgbO5mQMzwIKLG7GIwePB7ahDyzXhy80PORu37BZ7tYOKM6sGaBPIvD5zwfwN48
         o9mLvNCDmjy53wW8nUw9u7NgbLuWi4k8IpmYOzn8aDznOwo8Zz5svEIDIzyp5gc8
         hoBcPMQlGjzz/go80o8yuy3Hurr9MRg9bYCgO/z3STvqDPA7mlpuPEToSDx8xwc6
         UTtou+PYybuXnXM7oquWPJX5hLsyUiQ8tKmqO4c+jrwXQ6U8gY/mO2WFhDxX+Ug8
         4V5nPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgPQzhui5dgTqifeA5aYZaPe/8kjyVQ0m8
         uFjBu5E88LvTLFY7R1RgPJcw2zythTU8Iq/gPIw9jjzywy68oa1wu96bE7xp+vW7
         k3iUu7iKhrvqbdI7+n8bvSGbRzzfHO08t9knPTGf9DyPOv082KxVPfzqZbuVyQe7
         fDDEPHo3vjjKdRI8NLKjPN9nlTyGyWY6BTOvvDbrrDwl2747e3+fPKNgzzwJZT48
         /y+MuybuKDtkHM87FYzjPLNgbLuniqk8+rF3u8+VcDyEakc8yeHivKgtxDzG64Y8
         acGrPOB4izwohGg8V4JmvKfdq7sI4AM9UQR6PMdWCzyyP6g8XHCGPAbtlzxmGuY5
         XI2svMw5BDyLo9Y8h4/nPGk/xzyKA0S5hShuPPtFJb0hAlY962ICvN/8CbrXjxA6
         L9+MPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgSHeePGLdUzwAofi8df4MvMArILyiwBk8
         GHyMPH7iAb336WY9LyfAu+CgBLyg8Qy8bqG6O3Rig7yCOam8fdYWvL8UPD30ixo9
         9Efvu0MbprxEQ168DQiWvI7nmju9LNo7qo4kPbS1Cbzb+r+7EqZuu/zqZbuVyQe7
         ETgbOxS8GrzJ2788Dg4zuyURxzya/4E8YHsjvU+Cdj0h4kS8ECuNu/zaP7wxJ2C8
         7mVqPKt6o7xrbCo9EkkUu7NgbLtlimy86aHJPP0vOLwXVJQ7ryURvbDgMj0gtmy6
         vFA9PFz8QTyvDSA8Jlunu4cP/LtcjfQ8zSlMPKd6nbv3rFw8sphRPF/m9Tva66s7
         DvTIvNBNEz18AaE7AZYQPOtbXTyhGyc7XvWJPFKuGL2ezmY9XZECvEPmAzzuVec7
         hc4JPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgwuhxvEvuN7yjkMk85OdlPN+t3jysDge9
         kM+pPHNsrzuS5QW9beAKPd7htTxE/JU9RnK6PDKeJD3fxuQ8AwxLvADYabxcxIi8
         7ehgvIcxkbzo/028/5s3u/AegrsqplM77jq5u6jOKz3b+r+7EqZuu/zqZbuVyQe7
         7T/Nu7+qzzxZX8o89rjDPPCVA7z49H88t8JBO7Rg37yKcxw8+o4mO/gYQLpOels7
         j4ZyvCwylTyT1V28UT0lvLNgbLsYrC88b+kJPCsz1zq33V48fKu9O00EBr3+eq+7
         asQSvPlwFryG6eC7RhxhO7KFlbsFfGW8YoYbvPu5Obth4pS7ZcWIvGMVQrzoy6g8
         57tMPLXbLb0dMJG7l4D5u2wgJrwIsN+7RjAKPFLwlDt3ocm8t8isPIoydjv46Ra8
         HDwfOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6omwPBlKuLvrqU28R215POVyxTzEPce8
         0lRKu2dmGTxvfUU8hnuVPJArPj3OZRA9v79jPIj6ibsqoZq8hoMZvL2LY7zdnNO7
         x+FYvKK6A7xrRkQ9mw/Yu3i9wroGcF08JlIDPKhEHzzb+r+7d8LGPOub5juVyQe7
         7T/Nu53Zqjxo6pU8JBpxPKH1pTyWGoA7zd+sO00rJzy+b9A872mUPKHo8DxFx9Y8
         ifGWvKQjJLy7s6o8wtZcO9kSCz0cvAY8xl83PHE/ajy6H7I62Q/IOkyJDTw8uwE9
         u7mfPDdgjTw53nI8qsYHvCejcbzxowg99zo8ugCOkzzjV4s7K1mYPEkemTzl8tI6
         gT8iPEcxpDv6LAg9lzCqPL5lFTyJffu7bLUaPK3fUblkk5w7yBXNPKXlmzwriLi7
         CrkCPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfYwDPVR3oLzIQt+7u1crPOXMIT05xQW9
         mHwsvJHSuzwBv0o6f8TEO1kr0TzO0xM76tIsO+nIZz0xevW7L3tXvMK/ZbzlSHu8
         ODdmvOenjLytBja8px2GO+7aJrx0wG27yENMOtKLujvb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj3xJsY8CY8APCtGBTy2t0S8UQnZPBb1vzqSLA28b/+KvDYmNrvCSu07
         fbHxuxNO9Tz+E0K8NH4vvLNgbLtnqi48Es6sumQDhLyHOoC86WHuPIgkNTvVSj+8
         DZsuvJTcGrxN0dO7TIfiO73hoDyIJcM7DvMKvKd6nbtTPtW6eaDuO6yRKLy0AWy8
         7qeTPFp7DDsnoR28SrlovFWXILzDZnk71yFGvPiE7DxdzGK7EqvRu4FACLzEkyG8
         GzpEPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+zMFPS6qqbx1lcO7df4MvMArILyiwBk8
         J0YUvM9s5Tz/R806kMQNvI0SYbvVyZ66osVBux3FO7zvUky87ouaO8ijXTwV0X48
         zlg/PFHJ0LsvM/27/5s3u+pScDxszoo87jq5u7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         ykf/uhS8GryUy0M5seILvDZ9Rzw/aDe86v4BPcq1ILt3LS68RTHQuvzaP7wxJ2C8
         7mVqPMOTZbzc5O88/nXpO7NgbLtlimy8fTRRuQXADbyCiYC8e6b4PKmlpLrtG1+8
         AuiAuXQKTrzTT1K8Zx9CPIjNpLstLco8b1fvO6d6nbthpUi8cyAcO2Nptbsmozu8
         ENjsPNytgTtZPzy83IWNOvSRqzzF91Y7THt7vGkItjx1RGi8Bz8cvMLNB7zLeAa7
         /a4+PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg0we5O/LoFLzCD507df4MvMArILyiwBk8
         AsqEvIs+4zuajqq7/PY9vHrnWbxct0a8yOWxvDQ2hjq+jqM8gE3au40o4Lvzpn67
         sjHtu7QmJzxFLT+7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrymWEC8YGe4vN9nlTwDVYO8BVR5PFvwirvXDaC7MQTbu0v53DqeQ/U7
         E4WWvJ6kRD0jMoa8NH4vvLNgbLt2cjM8SQpfPF0FpLuJsnK8g1YVPfUbajolkTm8
         yRs8vJNG/rvk+n67rC7FunxhRj1XypW8B3RAvKd6nbsiBm47PHZoPM/2F7wfZo+8
         F2UaPKV7rbouuy+8fPl9vISpK7x/M1U8dH1hvPWUvzzLuDG7wDTxuynE4rs3PiS8
         zOahPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfXefPNen4LuI5Rq8EaVVPeVyxTxjfPG7
         /T/hO6z7IzzDRYw8ddmlPFdMkTubG888/54APcmXE7wA1T67CQ8nOyd7H7tEXhK8
         zi0LvLIgPrzBA/o8zfvWvM4AgzoqplM7GM2+PAjOTD3OH3w9EqZuu69v5jyVyQe7
         /PJ6PFXIHztrh++6z6/YPN9nlTwiGdY7tNxmvGp37TzxdoY8mX63PFHWAD263L48
         0dZPvGZ+NrwVn547AoWRPHOjcT1GEJs8UjNZOY36oDyy/jM87tEYvEk6njw1I4s8
         ySmNPHVknjxbZVc81haUu1+JlrzwwMI8yJEAPACOkzxpVyc8v+9EPIw5fTwg6pQ7
         2ysAu6A1hzyEyAc9vCUVPXjKBDz7XXg674IwPP9P2LzFLQA9pVc3vC3E5bstN4O7
         hX6mPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg0I0ZPb7jubzXUAW8u1crPOo3rDxa8wa9
         AHPPu69FED2ZfoY7A9kYOvdjWzzimkw79IixO7PpSz2BnFC8zxRGvJ1PUryjJKe7
         +3NevHHsibwbaDC86q0EO4GO07t0wG27fyNRO9KLujvb+r+7EqZuu/zqZbuVyQe7
         dfsJvKiyzDzycag8k1IlPGKDtjz2yUW8y8ffPPF5zrrFNBq8hwwMvDYmNrvmljs7
         A6NwvHgrFT0t+LA6/tsVvLNgbLtJMW08QJFePEdaxbtwm3G8k6oZPZ9SkDlL2Si8
         TIq5uyAGFLyB3/K70TG6OnDeLz0MxRK87kUUvKd6nbu2ngG51gZmPCZyo7t+fIS8
         zLlyPOfIwbuZldi7CByQu2wgJrybm248uEQgvLxsDD259yM7tC9AvGa2UbzePhy8
         hiaNPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgJRgIPUR6rrzwB8O7df4MvMArILyiwBk8
         hPL0u+mA+zyrPw07g2rWuzdIm7sYTOW7ADfzu6yT57tJDxK80yqwunV+trtW1uO7
         Iuawu14W87qI+uA8ITDVO4GO07t0wG27NgPWurS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrynzG88xfviu0kehjvrY1y8tlydPMTEQLrKoOq6TW5cO1LbdjovbDY8
         OQSQvMC8D7xDhGw7myucu7NgbLvmk6s8hHTMPD6I3js2nI+8ODavOhjspTt33jm8
         VR3yu4GNBLw3gKC7s/ZTuvVUQ7yzRNg6d64mvKd6nbt7Qo06fxZOPIFZTruHx4K8
         AOcRvPZ6ozv939q74mIVuwiL3btHzZ08g1Y3vGuL8TxnpMK6YGeDu256Z7nzgvi7
         CEqaPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgtMiBuRYKM7m0j845rRCePdro9zzOpbQ6
         y9qbOVBOE7wL3Kc7s3SAPAE/0TyvfRw91XfGPKAQujvN3iK88v3Eu5QT5TvXtyw7
         flbSOqjeR7whTOc6E93IvB9X7Dt1BtE8u1HmPFXeGrtZBss8EqZuuwRqHj2VyQe7
         /dSgPAzIAzpeEbO8YSGPPN9nlTy8cP06NLd8vJA8pzzbmvY7a2CYPMWlBD0m2cI8
         xHtyvENoibpf9x48UArPPLNgbLuLZgw9M9pDvBRiXTzQ2SE8ojX1uylYWjtUfYk8
         txBnPK2VNTwohGg838x+vO0WFbzk+O08Bmu5O6d6nbv2zMI85qSTPEAjXjxGkYc8
         3sCKO2FGqLui/+w8VMqkPHjKBDwrPJA8ncD4O1YjerxgqIM85/HXu9EjTLvpZ3k7
         xZIJPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXipJPL200Dtu04283XAMPeXMIT1h4Aa9
         iLxSPAtfrbzy6gw9TKrNO2mMFD2nJGo9ZkGEPOOadry/C6O8evsIvIuNPj1ixw49
         +/5NvDkwqbw9Ji68vFdXvM4Agzrp/6E7q3SkPLS1CbzaX405EqZuu/zqZbuVyQe7
         ujn5PL5sdjyelK08fXNIPKH1pTxfx+g7cIvwuuw8GDye59w8pEK1PNBu8jzNLyU9
         HSLIvO5mwruAeig8SGRgPLNgbLvQLgk90H18PGciqzzRW5K7I/gwPN+1rjvCYDY8
         QssvPMlfbTwEFZo8OvFwvLrWPbzdBkI8UfkqO6d6nbvvv5A8eUIVPIAGGjyI8Mm7
         a42aOwfHfbru7iA8flOOPN+WhzwcDM87W7CVPBc23DssoLI4++DUPNgpnTzFGnG7
         rVlPPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgGcSRvBWMNLwcGN08df4MvMArILyiwBk8
         jGjiu0uqpjsGP5u8sDWpO8XdUrvnSQg7APaOO6cd8rtT34C8b2s9vCwGZTtZeew8
         7l/Gu8oxYryddRA8sWJ7u4GO07tL0lC5EOB5PFXeGrvaX405EqZuu/zqZbuVyQe7
         ykf/uhS8Grx7Gg+8XU/xO0kehjt44ca7f53ZO5JMsbwMpIU84ZdvPO9Of7uDsxs7
         xkbzu82LdjpQMZA8q3oGvLNgbLv2aQg86EIAu8k1jjz/VA08XaEDO2wJVrzvRIc8
         dsozPKlrCLygdKW7m2t8O2vx5LsMY888QBz0u/u5ObsjjF+7m+bhOopzbzwxoKo7
         V4q7O6XQQLy/Z1U9dsjIPAiL3btj/gA8T6zou4trsztkA5q8gq4oO89hETzD2827
         yZO4uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgjiXmu9iVJLr9o9s7EaVVPd+t3jxUD6O8
         GVfhOfYJSLy/51s6vlQZPf5hAT0F7sE8ynURPWwg9LvCNoO8RGzNugjWWrzqHG68
         ak4lvGowMjsLwDM9QGENvVafwztszoo8t9knPeANVT3b+r+7EqZuu/zqZbuVyQe7
         vIKyPEyTZjuFG1o8wTflPLeYaDyT9ge8M8gdvDR/hztCOiE8gTihPCY3ADx2PP07
         ipyvvGo0E7w1Bh288gJRPLNgbLsX+Kg8Z0aWu/xxjzycxBI7G0OrvELZYDwXH5Y8
         ZOafPPZKfDxjCFk8pAxWvIqsgrzWVIk8KacXPKd6nbsF5oI8N5CVOyw5jDzhfA+7
         TpWhvLhKiDvlpLI81E2TPCDfmjtMSYg7gn0VO3TZLLxaqHg8CMwfPCd0ljyLTz48
         Q6xJPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgyoCQOnqe0znqWLS6mdckPdro9zz2HDS8
         ns+pu4RZw7t834M7HtaCPMhgpjzxFZ88grivPPP6WrtShaC8O51KvJv+NLplyt47
         0p0QvAjwPrr7PLU8v87ZvAaZyTzW5KY8L+sGPZGK/DvaX405EqZuu/zqZbuVyQe7
         ETgbO1V1Azwcowa81munPN9nlTzZL4+6PnegvPsGozyQdi88nGyrPHeOmzzWK348
         PYeIu9DLYry+QR08/qi/PLNgbLtxuyg88+FVu8wXmjzbm/k6b+7IvPQ15jz5/6I8
         fpm+PAbFgjzOAVU8PxRBvNeWl7wHJt48HupgPJCSKbt15ZQ8DgRFPBdDojw+5FO8
         gdqdvNgRETy5K5O697KVPJjfszxt13a8bJF8PDPfEL3QqFI9Tv40u3n44zsko1M8
         pNrDPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgIpCvu7aSMrsWqPU7RDmDPeqRCD0O2Bo7
         n+AMuxn21bsxHte6po8ZPEWbZDw/TxQ8gW26PIUxHrywuSy8n2HVunPYgrnG/sI6
         DD5+PIOu8bs3wE88W7sHvVjjHjx0qhk9u1HmPDGf9Dwj0pg82KxVPeub5juVyQe7
         fDDEPIivUTsM8yK8CC+PPN9nlTxzWK45d1aovFFwpzyf/xI82t+yPFA4CT0G6648
         xFEKvD6nFrzNpPs6dKWWPLNgbLsMuJ88ffm3OYQ+jDxMm987yWTpvJsC3jx+IpU8
         p+u1PLDVqzw4loM8MYj3u1cXgbzwJPE8lMoZPNJKhTtHgyg8FOONPJYZpTzxgyq8
         ft+PvNuL9jt3NQM8lFOfPDITMTy/Aqq7qfdtPHveJb0qQlU9FsDCu7/rIDszo7e6
         WjO9PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgxxN2OjpcGjruqbu69dbxPN+t3jxFKwK9
         VGsaPOOiVrxSi2U8dM+/PPt+rzzvvqs9mKasPDbaYLwFOJe85scovGN4Vz1K8KY8
         nWwWvOCCYrzxxyW8/qsAvVmFjDx1BtE87gU1PdKLujvXptE7EqZuu/zqZbuVyQe7
         gOAQPFy+NzzInKM8/gy3PPbMRbyoR088YuSkuxm+3LvAD+w7T3zJO32YjDv3g607
         LaFlvK/kXrwTEik8dCJjOrNgbLtWP/872wXXuWHZoTucUD48UEHWOFmLqbwGgu67
         AxCVu/jeCbwc8gy8WvDFO+d6OrxH6kM6DI++u6d6nbviqQ+88Za4vEoq+7uIt7Y8
         5amXPP+pW73o74e8ZiGqvISpK7ylOgG9WFBYu4dokrzD8rg8iA6oulvbEDzLeAa7
         1cxSvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCGSzvAEnxjueNUs8WNIXPOVyxTy+/Ae9
         EF4UvPyNDLwgeoi7WE/hPBEtAj3XVTk9UPjSPCfCdbzl06C8vtNavJU2dLx0JYK8
         fwT3O52F4D2VCvC7S5G9vOr03Tyt0Uo9JlIDPHKgsjzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu9WW/TxexMg8/7rTPAU5xrzmyMI6NHHuu/kLm7zDGp08ZppWPAlngDtKQWY8
         KyC1vAlghbzy2lW8jbsQvLNgbLsYtpE8AneuPKomcDxGYsE7VVHsuql/BL1zF367
         +AIIvJXFDLwOzLa7rwsPO5SDPLxKMRi8MgMdvKd6nbslqGu7wkoPvNOaE7wDd3o8
         giR/PGwVRr3DKY47vfBxuz4OG7z7DuO7DroUvIJ5Ar1mwg88SNaLurxfXbtG6wa8
         2tJLOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgwRCpu7L9MLxnQII8FsgKO+/8kjw/QuK8
         L9grPXH1kjsW6cq858SAu7sKj7ulC5e7I+oqPENUZbyF64S86pg6PM5ufTyDFP88
         0I+iOxr+b7xmVEm8kJi+O6vyfrl0wG27UU4RvLgGt7nb+r+7EqZuu/zqZbuVyQe7
         8IiGu/D3Oj3xyJ084NAHPLeYaDyXcgU9GFNCOxHbibwYyIc8XRldPN3XJzy8Vk48
         w9VFvHdyKbyFVCK7ioeturNgbLtkT7Q8Q7tJPHJ2ZDwBG5k8a394vGecBzw3twE9
         qwOzPJDvkjxWh4Y8eVo1vKAvVLyXIq88swxEO7uhqjzQ+4Y8ujqdPFzctDx2+/k8
         qE4hOdQTQLwSSEs8DLL6O4qgsbpxdHQ8vA9uPMnZh7xF/Z88RdQyPUElDj2JoHM8
         ommjOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg0LN6PKTH0rveO8+7df4MvMArILyiwBk8
         M08XvHdg1TuEQn076n0OvFnKbLs59Si85l+2uxAlobvhf8Q7X/CDPKtBHDwU3q66
         2BINuyh4ersXtxu8N7WcO1afwzsqplM7vqYrvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         8IiGuxS8GrxWyNC7xHLQux7ahDwZPvU6iEIRO2krDzyUuQ09DajwPGf7CT0A0so8
         hqemvLFD3TuElQS86LOEPAQJEjxuVps88+Q9PJvi0jx+ToA8A8sIvFOUAjzm7Hg8
         +tZOPBmejTyGWTY8tUuxu125r7t7i4o8VQZHO6P6YbqUwuE7RWfSO26DNTwGI5w8
         X/4DPH7mubuc0bQ87lB/PH8Zs7nDZeM7QlQ3PKflwLxuR/E8L3J1PCwlizxVAtI7
         QSFYPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgBv5kO3fFQbuniA05RDmDPeVyxTxmg7O7
         I8BEPP8W+ruBCjA8xpwmPZGrQj2JDnw9YmkrPYZ1pjuArWm71/gwO06aq7hxfcK7
         AKsgOzzhcDra+AG7BIEzvQaZyTxI11E9GM2+PHKgsjxjtxc92KxVPaBk5j3EFe09
         fCEXPUJ+ADphclO8lkXsPN9nlTxRXGM8U8bKvKiN3Tx7zAY9mTjoPKxqJT0yC4s8
         lWNguTehaLx8O+Q7K6VqPFJi3z0DxL66qkuMO9YtwjwWB5U8LCCIvKWpaDzM1Ng8
         JKebPNOIlTzOAVU8VF0ivDQCdbzqPt882cO8O8JcjjxwgVQ8VUmoPF+Nljy7ots8
         61SQu2naNbys7l88uh40PIZchDoeZOw7zR5hPCOQDb2D5TE9QeqguwRDUrte3q27
         YM7bPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAglh6pvGi0rDviDkc8BjyQPGgvFT2wvge9
         bJ5vPDQ/Dr06Hho7QNFePGOmxj0Onvw96B6lPEaLfLw6EJi8kN62PfHA+jz+UnC8
         uu5fvPiypbw24Ve8np+svAaZyTzfHO08FIqEu+ANVT3b+r+7EqZuu/zqZbuVyQe7
         /zs0PBVX5jx3BMk8wzCkPAU5xrwJOhA8SblkvI3smrwnQwg8KcwePPX8MDxS+Z48
         H+bivLIUiLznjyS82Moou7NgbLv/gcU8SthvPLgUGzzthtY66sDHu6Wk1rzghNu7
         t8UWvAuFBby2ANe7yHx4O4vQN7zIieO6mcEdvKd6nbuMuLe7W1QFvAhuILzfBqA8
         rly7PODVc73OeGu8QReVvGwgJrxFAL287C4+vNWK+bx1Di88D4hLuwNvqbon2e27
         FW2VOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAguYziu5lBE7y2pX08VXmGPGgvFT0SKsq8
         mgmmO2eDlTtTGxu8ptIcPQstkT24/pM9SvnHPKfvLDyAwhi8zgG4PR/Ye7yg0Iy8
         7jVwvDdoqLws0j+808PMu6vyfrnILAk8BkNZunGPAj3b+r+7EqZuu/zqZbuVyQe7
         YaFcOTD+9Dx+UUU8VfffPPbMRbzOW1g7mmOCO95lcrx7pD887qj2O3EQTznCSu07
         hqVbvN8yeDw2P5u8y/Hju7NgbLvxPTA84uSzPCelJDzTeg07Zuu5O47DrLwj0w+7
         wnuQu1uKE7z0QPK7UHKMO6WZnztVERK8HmAtvKd6nbuQ7sa7V6kqOspTD7vdsEs8
         /IwkO6MLBL0WmBA87CWVO83Oc7tpfAg8pcgjvO0zOjxzXxc73lYWu/acHDvD2827
         /SaIPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg5646PNZEjLyLTAk8WNIXPO/8kjzFZQi9
         eUdguz4MyDz2A8q7ufPxPApjbTxBFho9HZe/PLF8fbyKDKG8mXBjvBB+eLwpHp09
         vmyDPNcQmrzY+1i8If2Iu7jWqrsGmcY6yOvtu1hOPD3b+r+7EqZuu/zqZbuVyQe7
         BArbO1BqwTzi9s08yAjLPNn0xLuzVKY7Wc5zPPTnlbxxZUQ8zLEGPDYmNrssJXA6
         xinvu4YKfrwegzo9/nXpO7NgbLt+h0c86x+iPN+OHjx6PoI7WJuIPLgatbxFP+26
         8yZ1u0gtHrw2Lw68/CfiO2aPH7t6Ji88LaK1u6d6nbuGCea7LzIQvLgLpruuHcU8
         ub16PJTsPr1AVgi8AWpbvISpK7yjUom8tvZlvP6atjrQjJA6ynHTu0lMmDsnUh48
         dOdGOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgxIgzPEz8Grw4BCM6df4MvMArILyiwBk8
         1W99vIf4Bjwtq4m7MIPbu+GhQLs8Cxi8D7chuwRHzjtpXEm8iYL8uwWgCTySMHe7
         v3oBvNWTKLxYNj486q0EO4pfZDsqplM7dbIfu7S1CbzaX405EqZuu/zqZbuVyQe7
         7T/NuxS8Grx7Hb28z9q1OlNVyDsA9oS8v/wWPKsyBrujDRO8pQbjui0VD7yJZxi8
         2QzoOxI7qbpC+7882KmHu7NgbLtkeRa8LB17PGT5vzn2xH+8gLgpPHDxyjt0EWe8
         zv7Zu08HXbzIO3a8JpN8PJi5FrxT0EQ813xZu6d6nburZHS8QcL1umPkzbtma4W8
         jKdLvEmIpjvsOCO8i2iau1WXILzXYSA774Z8vFQEmjzTy467KtsTvPrqM7szo7e6
         oPiRPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgC891PMH7VLwXiGw6df4MvMArILyiwBk8
         QwV+vMlRHDxDk4u7ZtOYu+jHszrBm9m7osVBu5+Bsjype0O8VXdGvF7zWrwpd1+8
         JpNwvKv/BLwbG7s8ITDVOwl/ErzhOee7mIPPOrS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryZ8MY8jz0QOStGBTyqz3e8pCyLPCrWGbtSKA+8KRKAu/zaP7wxJ2C8
         7mVqPCrjRDw1d/a7HJsLvLNgbLtlimy8J1lDPKkJprr2IYO8IUd9PLzReDu3C2e8
         b5zfuxXMY7zasIC8tuqHPHCTwLuS6z48eHZcu6d6nbupMYK8zLUgO0aU3rv364G8
         Q9qruzibijuqvwm8syj4uieFFbyecvo7hoSAvIZlkjwCx6m7kwkVvFORuLvzgvi7
         Gi6ZPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgnssHPV6yrryZC8C7df4MvMArILyiwBk8
         a4ABvAQ5+TyzfN06is8yvJ98R7wJS0O8uPqgvNJGg7oeEZk8558NO+9YMLy62KC7
         WlkCu14xJzywc4K7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryrzYK87V+YvGKDtjx5JAU7rt2nPE3QeDvRVow8tivKOwlngDsvbDY8
         KS2BvMWfGLyackS6OloBvLNgbLsla248xNc2PMcvEDwgVMW7ZIGmPJ2V+zob3808
         ll0UPFgm0jscDBM80xRnvEbn+Lu0bEi6fbOPu1N5kTpczlE83AS0PLQUQDy/bjO8
         8/uSPHVXojrLDoE7C79rO8O6hDvY2Fg8kd6uPHB7PTwo+jg7/LUhPWWp0zyQPSy8
         U68OPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+AREPKtRQLxekw47u1crPOo3rDxt4QW9
         jKMFPOO/jTxfdB07TTM0Pfr5kjyVRuo6u6ejPL6PfrwGhI+8UXA8vEchwD1R8KC7
         4D1MvOX8k7zZElO8WEyNukpG/LvhOee7bVtSPCUacTvb+r+7EqZuu/zqZbuVyQe7
         7T/Nu6iyzDzHU8k8Rr62PCURxzxwdqu6p4rZPM//ITvMfcI8LrOqOkv53DoOWd07
         Mn2UvEowSbxBZjm74RwgvLNgbLtKGiU8fbYnPI5K6DkEhTO8tgH1PPzp5rrG2QI8
         7CW3Ohyzgruqjf2621gUu14BIbvkZDy8vwD1u6WupLqxlMI4nnC8PKi1XDsEd1q8
         lrLTPE4mBrtiTh+86OM7vPhyCrw+oMM7vBv2O79bpzwWIb86cQKGPYkA4DwsQAy8
         X94RPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgcY0YO5eZWrxwO0c8u1crPN+t3jx1cge9
         t6SLOnsbjDxqIga8HKciPdy9zjxF9VU96nOzPJS4frwDwqS8cF8/vEgbgD3f2tU8
         +apDvJ3forw041m82LFRvB9X7DsqplM7TvnLPE452jrb+r+7EqZuu/zqZbuVyQe7
         ykf/ujOOAj11b808Cq6/PPCVA7yuN+87jjUYPHRCprz14WI8SOnVO//62bo2oPc6
         yXmtu9ixXrzpCbo8xZSaOrNgbLsKki07bpQBPBuyiTvdz/U7pr7WOyYR6byKzJ+7
         n7upuz9aILyu8xm8iqPUO5a7S7yvTj07TQfgu6d6nbsSRPu71TqWvFI2C7xVCss8
         c4F1PP+lQ72osoe8cVGpvISpK7ySVPS8taJfvB8GALztRYI7DPQCvAKiQzm3wE47
         3Etbuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAghzocPCJoHjwmM5e8ot1YO+qDczwnW/W8
         Ehmgux9JWrz3I4s89gFcOjnoQbuGMiA7gRM4PNJeEbzwjrW7doJ+PAUpSz0lSP+7
         e8UfvNZIfbzhajS8EGZGvHSHCjwGcF08Ny9FPKhEHzzXptE7EqZuu/zqZbuVyQe7
         YaFcOYzWDT1zsEg87nNqPNn0xLtYwgg7B7Vju29X77t/jXU8d3d7PCxc9ToVlwY8
         7YawvJ2/hrxHl2m7dCJjOrNgbLsmkKM8iKiaPA1AjTyuSsk70hWtO+cd07zOtZy6
         0g3Guh90B7we9du7Kd6nO41WDbz2JEy7inXKu6d6nbsQ/3670rBLvAGTf7tZNr08
         zRZXPG2PMr18JX46lBDcu9l40rvdzMS7pwR8vC7yjrtbgaU6GaLFu22xgTtaL+O7
         PyJevA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgvtdNvM4bYDuj5+o7WNIXPOqDczyCyge9
         LHixu5MeRby5C2a6FpsoPW0OqjxT4NE8vsLmPKD1gbz51am8JNtivOfgabwIcKA9
         VohyPGO3m7zReFu83mwKu4GO07tL0lC5W5PTuwjOTD3b+r+7EqZuu/zqZbuVyQe7
         dfsJvA1UozwYJ808ryfjPCtGBTxzpAM8gc8rvHx8DrymNXg8UUHbOxYeN7mDsxs7
         /TGwuopFQbyJMyI9UT0lvLNgbLsNRyE8U0Q9PPwcVjwz0RW8YR1LvB7PCzvMM+I7
         HiSjO/WfYbpqbi85VtKJuhJHZzxd9A469lxou6d6nbvSpHw7DtmFu5DMATz9OFq8
         ddPCvPCHJTziW1W8wSxyvISpK7w1ypu8px2+PF0lBrsvNoa8w+4kPUx25DwB/Iy6
         90DdOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgKDlNPIvkJ7zQeec4df4MvMArILyiwBk8
         z2ALvA/nJjw/2Sy6EEP8u8Zc2rs/tsy6KkKguyGMYDzi06o6MqMLu5GlA7xakRO7
         X1ibu8Y10bhvJJW7ekUbO6vyfrnhOee7FIqEu+ltj7vXptE7EqZuu/zqZbuVyQe7
         gOAQPBS8GryoVA+8MjDMuzZ9RzzfYrC7sdBWO503+zmrs48845h7PCS/ITzCSu07
         vaQuvADTBD1eacC7pX0TPLNgbLt5mJ87HtpgO8VXRzzYVai7QGIIvHCL3zuWIYQ8
         Hdp6PIkzJzxT3zM8Q25OvCixoDx42Iw7FgQoPPu5ObtKhGo8RTWmO2z+bjypAi28
         oWzNO2hFxzo5HMK5aKKpO5BTCjyaOQw7IYAAvKUm4Lvj9QI7fwK3O1gNkzyozZk8
         MJcNvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6fTqO8FGP7tP3ki75OdlPO/8kjweD5i8
         +rKNu9kxc7rmhaQ7++JqO85QKzzSar26v79jPGe9Ubxvx5m8tTpBvPGPIbwnTTk9
         4B5oPA/L1rswdgC7YRaFvFafwzsGcF08o4dfPIIf5DzXptE7EqZuu/zqZbuVyQe7
         BArbO45oiDwom0c86kWAPLeYaDzbU/e72K8ru/kQezudsjw8FuyJPGkuPTwyC4s8
         hLPsvFXZhLyM5nc8CS6NO7NgbLv4p+U85ojsOxfHiTx+1gW8yzO4umG1xDvPmUs8
         ez2KPD3kPjyfNJw8FZq5vI/chLxFxsA7NpfRO/u5ObtREdI83i6APPAvlDxINX68
         YpFTu9Tqgzte+PK7/qatO3OqXbu/jwg8hRgPO6PYIrxr2408DiWrO88glDxWSn48
         Xa1Uuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgOKAPPHBIhLuI+VS7WNIXPBREuDs0DCW8
         i0g+u4Y62bhC+8M78YLKudoJhboQXBm7/OghPMa2q7qIjS888JWHPDX/4zu3CyG8
         glThu/4QAztuSAu8KWKQvC8Pqzw/nws9XX4QPGdDYTzaX405EqZuu/zqZbuVyQe7
         7T/Nu4kiEjz3ZTO8WgYmPB7ahDy9boC7a5qOuh+qbTo7btg5rYFnPDn0bTwMBJM8
         3ufDvD7u+LuT3fq7NF0OPLNgbLuTA+M8JDCuO0xEPDwiKXC7jY2gu8WD1TtfHWI8
         5SSTPGjmWzwxNqk8DJ7HvEgNg7xsBrI8rJdaPPu5Obt+R/E8D9uIPD+FlTyIep67
         LQoWuVg2zjlydfI8TdHTPFubBDsDlEs8a83mO4zpE7zMQFM8YEL3OzqtpDwQeoQ8
         WqqMPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgx1DhOyRws7uXOs24SYuKPeo3rDyscHq8
         ybZlOxIVWjoq1sE7O2/iPDryAT3Bir88IOkZPcU4tzs8UWe8ev2yuAHT77t5NCW8
         8qn0u2fOPLykodY8feo0vSGbRzyptSc91+fsPCEPEz31nIo9EqZuu1ULkDyVyQe7
         GF14Pac7W7qtAeA7yYnQPN9nlTw6pOQ7LdSYvJoWuDwoSaE8SmT1PJLzVj2tqvY8
         cAL+uxegH7xs+kg82w34PLNgbLuZkNc7KDjTugNsxTzn+Bg8ypznvBVG1Dy2Fqw8
         WFqkPNoR+TydhZE84oDZu1/3MbyGq6A8BIqEPNJKhTu7u4g7x26OPEhHizweABw8
         nZpkvC2Z1Dr1LRg9mtH1PCMW1TxFsZk7NFJwPFHDGr0w8E89/LsivIqpKrtlSuK6
         tV5iPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgNEOrOrluubt+AqA7zEa3POo3rDxsJmm8
         TCP2PCuAMLzYzP87sYwzPZZzGj3SlRk9PNrtPEg7dbw6xQC8/yUWPeV5jTwvUHc8
         EKOtuzbBjrykXzm84lEGvfKuTz3ZpBI94EvsO9GOIz3ZO008d8LGPPzqZbuVyQe7
         BlOUOytsQDy37mM8TMrsPB7ahDzsFLU83NAnvLO+fzvI3mQ9+lwjPTj9KT3jPxM9
         yNXkvClCi7y0Pwc85cWbPBuVrzwjrvQ8Q6R+PM8rFj1E21w8SZfovBJA1TwsDwA9
         s6G2PHuejjxiklw86DVRvB23jrxbH6I8SiT2O+Pc0Tze4yQ8F/u+PDQjpzyJQrM8
         FJyQu+nPf7qmzb48qeK2PDITMTy3NrA8XKGDPMS8Ab2NOR89LSdtPGb1WzzuVec7
         Ls8yPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgg7SWvLIy67so7788u1crPOXMIT2Mygi9
         1P6sO3GybLuWdKK8ryRhPcLJmzzvHn89A8bEPFaJgLwReaC8VGREvBUzwDy5onQ9
         LMomvKSxpLyc61q8mw/Yu3i9wrpL0lC5xgqrPOltj7vb+r+7EqZuu/zqZbuVyQe7
         8IiGu/D3Oj1EKNA82q7MPPbMRbzxDdg7nLWSOjTt2bzVe5Y8eGMgOzYmNru2XXs7
         StL1u0iDi7wK/xM9Ji/Fu7NgbLs+c9c717o7POCCXTuGxtA6GxGDO6JowbwlyFo7
         VpdiOqeqg7u9aEo6ntUOvOmdE7yraYo8C9miPKd6nbvU0d476BiFO+dUQbuHQsI8
         gNZnPNdOUL1XDYe83M+ovISpK7wUzr28lt6FvIgvIrx0CtE5gzsGvO3mOrv6HzG7
         GVk4PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqLHyOkZV17ocoh85wmdfPd+t3jwBILG8
         fskOvKECobrX7kY6fzJXPLDwoTyJPKM8JmnYPL2lAT1wlI65C06zu1JVaLzn/Ti8
         8j7ku6sCL7zJgCu7LQgrvfjG0zyqEd884LoxPflOGz0j0pg8EqZuu/zqZbuVyQe7
         /dSgPK2ERjs+v/M73z2pPN9nlTxZyM67Be0JvFngOzwtnRk8pDmTPF151Tws8qY8
         vGPjvIXPIT2O7EW84LbzO7NgbLsSfbc8ztcTPPe+kTzAZta7uiQrvATrBTw8/7c8
         YVeEPAjxdzyTGJc8i+aavFMXijyCAsQ8Rg5huad6nbuJcak8h9ufPIvSkjyDyEC8
         v53uu4hvRDsVZa881aiSPH8Zs7kL0GG7ZiaYOhT5AryAMSk86DsaPLMA0ztglgG8
         LYxbPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgx0u8Oj5mGrxqpA88u1crPOo3rDziVga9
         mnMGvJ0oyzt9Db+7ifWXPLzyC7zgrKW7F4gxPPCnez2YqHm8kyZFvKCVbbwPuHq8
         63FZvMzilrz6VES8it43uIGO07uYzfq6XX4QPE452jrb+r+7EqZuu/zqZbuVyQe7
         dfsJvKiyzDzNp8g842JuPCURxzxOkbm7qL57uvbvhTtFEts7q6MauvxNmDn3g607
         nutzvEDuGD0q+QQ8IVPzu7NgbLvGDGk870TfPAELijvEPcy7350evB28aDxVYdE8
         ms6QPP7NvDwpbcg8JVHevG2ZPD1VTFC6/drAuad6nbv15+g8+u6HPNkipDyOop+7
         bcQKvC9zhDxQ6kY80nCSO8ssXTvfbgM8X4UKvMt81TufI/G7wea2Oq7y1rosQAy8
         HhW0PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgX46RPO/cary/n2645OdlPOVyxTyx6Me7
         FnsZvP53izwkC+26zGphOfx+vjxp29g7XZaDPGau97t67gm88YZhO1s2ODw493k7
         AMmJu9NV/7s7GOA7mEQvvSGbRzw/nws9oNVfPWdDYTx+0TA9d8LGPPzqZbuVyQe7
         O97VPATqtzxx0I68/z4ZPLBhJjwttSm8EmacPP2C1Lvv9WW6xHd2PJfwLTzWK348
         UE+HvH76IjwA2II8dKWWPLNgbLurIpY8dFOtOo7WjDsf52K8gTKuPFoUnrthw/+6
         4BeEPCi3lTsrPcQ7u/nou8ltUzwpq5o8n+e5PFN5kTohC/I77zsvPEc+lzsigxy8
         q3JmPP+UHLsTKKI6pFKQPPqsEj1jscY7F60qvE9Uuzyjie+79CPOuvR8eDx1d6Q8
         3NlkOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgtvZzPPW1XLw9kMQ65OdlPO/8kjzCSWC8
         W+ePuklDnjxQu9o4ElIRPa2QlDzE6Ko7QnzMPCrcBD1YHYi8SX4uvHn20DsBudi7
         S+MSvN4tdLyH8cy7GLL7vFafwzuh2Zg8JDJCPQdEQDxZBss8EqZuu/zqZbuVyQe7
         /zs0PI5oiDw/Pkg8zuPCPCURxzzOyaQ5m1WBPGLxwzp5mZs8iMmtPN4TFzzWK348
         EE6JvM2sw7uhg3A8+YWwOLNgbLusIIQ8y2yPPCGSUjyTfvC7xMaaPK4Q2bopoOo7
         oUivPJhw0jsfF248WQ+BvPLu1rqHWQ0921WkPKd6nbsZfY08YCXZPBJf/Ds1Ywq8
         yAx/PDXB2rphvAI8/pCqPCDfmjsAJZg86CwjO6f4njybxZu6ZDLLPCYurDz9BW05
         9qufPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqs/wPK/XqLzLKV67df4MvMArILyiwBk8
         qo0xvCsozTzaXua6R5vnu+mAPTtLwsU7sjTIO9UZO7wtrku8y4KZu0yJsDwV2t48
         JW2PushURrzY+v67S5G9vAaZyTwGcF08DRT6PKhs0btZBss8EqZuu/zqZbuVyQe7
         ETgbOxS8Grxxw7o7xHLQuyURxzyICUy8LBrhPOGVB7qxRyG8JAgBPPzaP7wxJ2C8
         7mVqPMqXibyZaBk9HRQ+O7NgbLtlimy8WSTyO1zrHLzT5Dq8/tWxPGacXTtBDD27
         HKP1Oy4VCLvpH0a7SU8uPCRLkLwV5Ss9t5AIu6WupLq/Tvy7+R2+O4r8fLuuulW8
         KYXIPFVRGjuzGA+8ycA2PEGlsDp1rDw80BRVvK2I7Tz8elG7JmAdvO7rDjzyxQ47
         4F5UOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgoLi4u8qLFbwxGm48BjyQPOo3rDzJFAi9
         DrovOVFVTjufIjm89PWPPI9irzuimW87sz3LPHqKYrz4N4a8YFHZPcUsMTy/YHq8
         ghljvKLLpbzuIi+8gkWyvB9X7Dvp/6E7UU4RvBdNfj3aX405d8LGPARqHj2VyQe7
         bAWFPcOKfzy36sM8gXPNPHroZrwC1zM8YAjwOyiJTLyKTgU9VkLMPOfP6jyHo/48
         I3fRvL+2l7yDxq28aO3yPLNgbLvjV6A8K2s4PMPmwzxQtaE8xroPPBuIHby2gTk8
         9x4xPM1chDyxv4s8CHOgvA3ZkrwCKaq8HM7FPEz0ADwPe4M8Pqqgu21v/Tt0QBY9
         7qrEOw8cnbvublo7mM6Xu1ubBDs2blW8ojQTvFrkHTzYb4u8nSdKPJZRqjxmysE8
         GdlCug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgYhmCO1lHBbzxF6s7u1crPOo3rDxLlAW9
         60YrPAAUzjv6ZRQ7RbXPPBW537tVpXU9WreRPHNIbbxhgYe80rJXvC3WU7vRZp09
         XncRvHuJjrwQslG8bjpAukpG/LsODa+7ytYqPJGK/Dvb+r+7EqZuu/zqZbuVyQe7
         dfsJvKiyzDzB48Y8t9alPI8NAbt1KXk8DNwDPAQHJbxwBgU7MShiuzYmNrtm2bc6
         /Azvu1+MELyvAxE94RwgvLNgbLtBpG87cAWQOzNnNbpdJIY8jm0YOv5DxrsxXYe7
         Z/PJuqY8kLvquXG7WNAjugyVSryuw9k8ewXDu6d6nbsHAZg6NCABPI0DxjqLWQA9
         2dUCPET20bxj2Qm8IDSkuyEwprtFSGY8pfj+OqAqR7tQRJg85eQhvAfNBbz64I27
         I1ojvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgRrKdPOeSlbuAsj+8df4MvMArILyiwBk8
         JUf8OqSmojvSzYc8DAstvGjvUbzcQEG8c0ZYvDhhdrtOhIA8B1uOO9uqs7vKppS7
         AYSNu1zjXTwAgKm7yDNhPNI2O7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzagaC8flqVvN9nlTzPjTq6kCNbOwOyWTzfzSU8dtVhPIx3tTxARQ09
         xu4TvdkADjxlgSQ8B3DPu7NgbLuMY/s8a22uPMQeSTy8wZW7S3qavBsX0zz41Nc6
         JIg7PDJ/NDxiJ6A8c5vJvK1W/LoXz0o8gZ+Uuqd6nbus/rY8G72jPCKrGTzcWT+8
         IX7qu4+qDjzKKgA5KBE8PFksrzlK4xc8Tq8tPEZpyLwqVRc9+2pjO5RWTTzFGnG7
         g2XpPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6XxTPOAHP7u9FAO89dbxPO/8kjwC/ge9
         W8wEPBw94boIeJI8J1TPO6CxvTx5iAM9G5eiPDVYbbwS1Ze8fu85vFShXT2J0gI9
         ipZnvA/WqbxedU68+uB+vHi9wrp0wG27+1A4PbS1Cbzb+r+7EqZuu/zqZbuVyQe7
         8IiGu4A/xjtoV8w8jc4IPKH1pTzsZhA8uTM7vLAoBz00brm7x3TyucKPyTtaZ807
         S2b7uzTCZbw/FRE9JVBmu7NgbLtwACK7UPBwPBY557sUz0E6xsz2u5Rs3Dz5A+g6
         3cyWO+7HIjzhm1Q8R0pQvOuuFbzjQLo878GVu6d6nbtcV7w7SsSZPJQBnzsjDy+7
         RibFOvEljTz34Be82p3/u7hhMbtV6qG7iTFRPJg60bxflxY9EMyYuz5nd7sJNzs6
         7kbiPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgxKk9u3eAFbwobUc8zAtuPeVyxTy/Rpy7
         JJJMOqwejTtqsRG83iiaPN1qBzyzhyo841rqPM8EAbzYfaa8kaAgvGprbDw+26I8
         /T/euwFcoLuhQ747UGbwvHi9wrrp/6E7028uPcMgojxZBss8EqZuu+ub5juVyQe7
         nEoOPfiBtDo1seK7cAu4PKH1pTzPstu7YRTGOa/OQjumcb87XZo7PO03hjyjgR48
         iFeTu6XX9rtWjwc8xZSaOrNgbLslWZY87sGtPIt2YDx2rQO8ceomO2hixTs90wA8
         pH+APCS6kTxvxIc8X0CJvJo9lbzeNog8TGrEO8DUrjt0a1Q8W/nHPFoRijwEZnS8
         HA8XPC/8Fzk4hZq64MIwPHQIRzurQDU8cf+wOsAzsbvxbAo8loaMO6Yj2DvTQAS8
         8N7oPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgEDxLO8ntHrxBBfo7X+fLu1j/bLsR3Ai9
         QpoAPaWgtTs7AjS7A9y+uyhBM7xfWSC8kpVSPDSkFLwlphi8v7jfu+p7yTty8SU9
         Ze30u2ttU7zphOK7hdUGPLjWqrvEySu8GiIEvLgGt7nXptE7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj0wKKw8txOPPLBhJjzpYMQ8+i22O06+rLtgvSc9PDjwPLz9tjzg47Y8
         kUXLvKVqyTxlKL48Ya2wu7NgbLt2a+o8usItPJHb/jzUhqw8wb/DOtFxvjpYNLI8
         6dG0PMBHwTxlV408eVOAvILhUjwDK648E5fAO/ZSqDwiu4k8kU2hO5F7sjwZmfU8
         MZXCO77Egbt3Fqk86gSlPIqgsbpl3T88Am2sPHEaojspaq27/0P6PHri2jzuVec7
         NZgnOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqFA6PAz3ubsCyXW79UwEPO/8kjxIFsm8
         GA0LPVhg7rrJGdI8K54gPC9VC7wlIZM8lpeyPB00FbzW5/66SK0tu/Pjvjv2tSw9
         vCgkvOb+grxVkzy8vFdXvPjG0zzILAk8yENMOmMhgTzZO0082KxVPfzqZbuVyQe7
         YaFcOcPB1DxdGlw8v2y4PDZ9RzzQhd88xTahui+7pjwKSAU9sTTZPGGlgTwm2cI8
         H9jlvM7CpTx89ug8XJaXuLNgbLuvUSk9kNCkPLmg0jyyBmg824qYu381gDzsEEM9
         1hvqPCzd1jwGNPw84gsJvXFyNT0PlFS7KB6zuqd6nbuqRw09UxBuPI7Z6jxzZZ08
         ur3DukdEkjxrdRg9kdjiPPLMjzu6tAQ8s/OoPOX34LiqvRE8aI1mPd3YCz3Gipi7
         RUorPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgnSNKPMIurbvyqKO7Ht0+POo3rDxEfAe9
         oT3hPH8o5LpD2Ms8TwxHPVYgnjxllYw8vUPzPJTpbbzFHJ68EXVfvDXydrwMbQ09
         PZSUPXk+jrybATe8sWJ7u/AegrsODa+7vqYrvOANVT3b+r+7EqZuu/zqZbuVyQe7
         fZdXPBcbvDx+nco8YJ3zPLeYaDzQrCw8liSZu4E/gDzfpAo9ykvnPO03hjziXUY8
         ODo6vI5n97upP1g8a/8nPLNgbLs0UJQ8/ntMPLdF4DxazrQ7CP0PvN8AoTx50hM9
         NmEDPX6VAD0Xq+Q88F/TvCdPHbyqaM+68msVPPu5Obt6BeE8639mPIt6/DxKYGC8
         jydkuzPtmzuTqI47YhqRPFubBDux1Y27iaK7PBoiVbtDcYU83tcnPeVzDD3cI488
         jlv5Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgHv6IutGr07vAF/47uP6ZPO/8kjyfn7+7
         2YSSuivj+Tht4327pbEDPKg93rvwL5k7lotHPDtv9zwzTgG8rr37uz+gOTvrfxe8
         MwbXu9OaUbyL/ge8C5ETvPjvEjuYzfq6WbKQPLgGt7l+0TA9EqZuu/zqZbuVyQe7
         7T/Nu8V1RjypXQW7P5RSPB7ahDw1yj67j0WHupFkCLunhCQ8cv1dPOlHyTzZytI8
         Mnl/vCbmID0GMlC8y/Hju7NgbLudQ5o81hpkO3IGgjxuUg87kY8mvEyPdzxa4co8
         9+rFPEhW0DxKJec8qZHjvGyHujyLqQc80lqMOfu5ObtVA8Y8+R6hPGA7yDwkl/a7
         3+4bvHXdAjzCduc7tIOFPIqgsbpajwU82x6KOyEe+zqEqlC7fvOuPGWRuDxaL+O7
         z+lzPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgp/gQPIpzwLvKwrO6u1crPOVyxTyMMCK8
         2WDJPBhPqLpPbHw8/wpCPe5lmbu+tC89H03nPMdhID31oIS8amn0uzWJhzsRYBy8
         u5JCvOyujrxQKA+8of1cvD0/MzyYzfq6q3SkPGdDYTwj0pg8EqZuu/zqZbuVyQe7
         7T/Nu4fn6DySpWU7CM/2PN9nlTxWfcU8J3lzumaugjwDEBg9IwjLPOq/pzxuzs48
         Md15vPmjCD2qgga7/nXpO7NgbLs6LJU8Iz1ruwU+tzxeiIs8SXRBvCWP2jztaT09
         X3vvPHmEmzwW/Nk8mjTovFNYlzwiB1A8lVQrOqd6nbvxpuw87P68PMmb5jwdkL48
         I7kTu2eisDzyJRw91XnzPI83Rzzk9S08DrK0PCixhbxSEwI9Cjp3O8ljFzyTc0a7
         6NNjPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAggF1DPGF5xLs5l367o3szPWgvFT1XYgE6
         g/KFu1+OoTvGqaE7J8MPPJ1DDj2HEGs8W8mQPEd8ijtwdhy8r45EOmiq3Dvp80+8
         yh9LO1vYZrtZ/s87WL66vFmFjDxszoo88n3zPGdDYTzaX405EqZuu/zqZbt212g9
         8IiGuwz5GDwirTG8BBGVPLeYaDwRFsa7lKuju+lfNjwhjac7icWAPFHWAD2zw9o8
         U9VovFTfuzs3szu8vWA3PAQJEjx76NE8QeRiO6+pZDzJC8O69SnYusikgjx4ZaY8
         PizBPP9IrTyj8MY8/2i5vGBRaTuqTS03S7oOPKP6YbogDuE8/yYSPGtfszzh8lK8
         tPjmu6JqDzxBtgm7CCtcPNTuGjyicxu8I1ZqOjxhWbtHezA8sEB+PGyzvTy99mg8
         llgOPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgYbzhPA6F07vv44m8ot1YO+/8kjxaz+28
         qMdevD8hGjzvnZ06KqCdu/tcF7xBzI27f9zTO3oxXbxaeRK8v650O4GoMzzm0LE8
         jLVFOtXkArpjx/u73mwKu6vyfrnp/6E7LeqCO+ltj7vb+r+7EqZuu/zqZbuVyQe7
         BlOUOz1nJD35Kms8Hd6GO7eYaDxXJSa8ql8YPJD75Ds+x5C7rZM8O0cIUDujgR48
         9JxdvBG3pbtcGIE5ueqRu7NgbLu6fSU82plbO2UZlDu8IZC75BcpO8cnrDzfaKK5
         o6kqPLJaMTy0DpE8rpm9vOlo7Lvkju479v9JO/u5ObtbIM48tb0KPGkU9zsfBk+8
         YjB5PMqoMzwcPIq7fCsuPGRe6DvuDy+82GnguYYn6jsGPVk83v3WO98JATzzgvi7
         LZKDOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgTYukPJ/czLvfIC68mdykuwyeDLrT3gi9
         7lDROnOXAjyBZHU87Yrwu9cyArl5GSG8llSou45FVDzC2RS8jbkUu7AzHrwFvx+8
         7Dx4ud1O+bvTZT486XvgO0pG/Lt0wG27NgPWurS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj1snIw8uPeXux7ahDyoTaW6+vOCOwnJbDzVKPC653CnO46zpDws8qY8
         znWQvNSOzjtT7FK8qvPJuQQJEjxSrs48g1U/O+0jhTujEcK6vsO7uy+DtDwCYiY8
         s5KePB3geTw8o6M8J2WivKY5iLsS8lA8ZhUCPKP6YbrPV7s8TwNdPNjGkjwJDh68
         AZ1cuGaZMTyTcCI7/55rPCDfmjsxLyQ8NlOcOyRTgjrHYRk8Tw2jO5nhhjwB/Iy6
         jymkPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXroaPCd+HjqUfw+84I7UPO/8kjz9EX+8
         7LD6uy4qCruJiOE7L+YKPCZ7yzwdKBc85v+LPD2zKbtKUYu8LdMDvFcdpTvGgzG8
         FHs0vBZVY7zq2hQ9zfvWvCE9tTwGcF08WMwQPdKLujvZO008EqZuu/zqZbuVyQe7
         BlOUO0HF+jsGk9U7Sc+SPB7ahDwuMbe7gNnouwniYTzPAOy6Eb3nO9c89DvJiBY8
         jBvVvI1ZFrx4MS+74LbzOwQJEjw71YM8qSUxPPyd0zv/FJO7xEBlvN0QzTy/tgg6
         18IEPCVkBDyfNJw8AtDCvDG2cbxYPcI8eHZcu/u5ObsGFc085Dt5PNwewzuuy028
         LJXIvMrqPDzt1PK6KL5TPDITMTz2aPc79JEXO/F8nLubaZ88UvYEPFYMbzwriLi7
         G1R7PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg3faZPMKy3rsPehK8/Fw4PWgvFT3sf467
         dXCnui/8CjwvNjQ8qym6PH/mujkN5oE8lPvmPOe4JzpRd2K80kAFvG/qmTx/qvi7
         brBmu8/zGLwgmEA8XpPtvPjvEjsqplM7mweCPbgGt7kj0pg8EqZuu/zqZbuVyQe7
         ykf/uokiEjwSmoS8aYm/PKH1pTyCOJ47SaiSu7N1zTyYstE7G3RZPL2xhDx2Qw89
         MWoAvUMlArxEuhk9rvCrO7NgbLvn/xo9tk2YPPQaHzxb8By5EHLYu4AU5zz8oDC6
         MBodPKEvNDx8nqc8jvnCvBMuMLw3ecI8uiFquprNFLtk+dQ8skGyPCsa7Dv4y967
         FpPoO478Vjw1WKO6X39QO1BCsbuAqDs8oVRpPIvaB71XQkA9npbiu0z56Dv2zok8
         LNACPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7dvcOpiPE7zG4gQ8u1crPO/8kjwZ2Ai9
         ZGccPBgmZztib467hYB4PHCUGLxv6DG7koRuPKLAdryriZy8VFdKvHWwyD0Lmai7
         FOBivJAloLwDIlm809wevLjWqrvp/6E7GM2+PKhEHzzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu8l9sDxrS888mcGOPGKDtjxK6Hw8TzpdvPBBzzxD50Q8KwWLPI9V+jskOm48
         TZgqvA/58LvTpqY8J1F8ObNgbLs17mE8TsylPIiYlDwU7U48iyUhvJDy1jyt5dk8
         4tjOPCdwtzznOtA8sQ+rvMsUHTxC/n08glZdO1N5kTqfYMg8kHK+PM6nyTxy7D88
         kByTuyyDjDwAbCI9ybYTPccNgjxuWMA7pVdtPIM1I73wTVc9Gh4evD2I+DtPlp06
         eKAMPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg1E3MOriK6buT+Ms7u1crPOo3rDxH+Ai9
         ZXUePFPPqzoTURm7xe9DPebGw7uoxTY9vMy6PL+8XLxOl5m8sYJcvDWfabwAz328
         IFQ6vH7WhryOPJM9f84vvIpfZDtL0lC5PhyKPCIgwzzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu6iyzDxols48Pk/OPB7ahDxz0pI8k7H1N0l1Gzy8TGE9kWcGPbgN+jwxTgM9
         YurtvHntFLyPKTi7Ji/Fu7NgbLsJFt48rgc8PLBpBT06FE88IaXduz1kkDyWoBQ9
         C0PNPIqJtDyjSeU8kkrsvLutcLzVLFo8k9uau/u5ObtdPvU8+RilPA4+0zyfU7s8
         b6AOu89GvDy7ovw8hq69PBWGR7s0lNy7VDfCPIFFiDk4fGM8QXUbPcinzjz3McO7
         j4kiOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgLAA2PK2HsrtMvHa7u1crPOVyxTySRQW9
         W+HJPAfiybpOH6o88hUJPRNEqbrp9KQ8lFKtPAVXQTxE94C8L/NPvMfQVbxEjn68
         xKktvGBcW7w+Rh4909wevC8PqzwqplM7XX4QPJGK/Dvb+r+7EqZuu/zqZbuVyQe7
         dfsJvIfn6DwoB8Q8XIu1PN9nlTzMeWQ8Y998uv2bNTyHmwg929CFPFEJNDxS+Z48
         TkXYvIDHjLt/fna8q3oGvLNgbLvsZb88CGdwPPnFizx2ekE8N07Ru5V1ijyIcwI9
         ywXEPBalzjyYAuo82g7LvGBHWbz4r7M8b+JWu5CSKbvbUdY8iu2EPKBCyDzqrlA8
         D+X7upAZdTxWa8U8zKSaPNl40rs5Qps8qxqHPAizILyg85s8nimTPONeTDyOhdi7
         aBqBPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgoTn4unwL4LsZkBE8gWJSPOqDczyQo7a8
         3F3JPMNw9rtTGcO6L41APTzp5TyFTDc9/NbnPNc3fbyaXgi8kvScPPZaLzw/p4A8
         tp2NPBNukbyt3wi8BbDLvDfJHD0L8LQ8mUKdO0nPCj2POv08d8LGPPzqZbuVyQe7
         YaFcOb5sdjwAhz48mADxPB7ahDwfeYI8lYA/vEseJTspD049iS0VPX1GLD2NvOI8
         /R1OvLh3ZLwGDqy7+7rWPCVbPj1jZz88a0Pfubv69jzArSw8eiT3vNyg1Tzsebc8
         EA+nPIbTjjzeJBY8FKTeujXRSLxmkY08T8RFPOdSijwL86k7+nw0POdPizyRbg88
         Dtrnu7P0r7vgqLA8pg+jPIxJe7Z4TFM8XqpfPFb4Ar2lkx49DOchPIlaVDxQzpE8
         aknjOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgWNl4POiEnbz4+PA7df4MvMArILyiwBk8
         k7o0vNcLrjx6DO27/DcCvPsriDtZV5I8c/F2OpAKvLqHlUQ78ptDOqhr5TlRe607
         B9gmO8RpsLsl5WW7UGbwvMF+/Dx1BtE82PPPt+ltj7vZO008d8LGPFULkDyVyQe7
         Gnq+PRS8Grxx4ra8hVYxvESrtbyaoz27aQGyPGKBkrzX6xs8ZUwkPDYmNrv3g607
         EEr5u8h8P7wWPmQ9+iqVPbNgbLv2aQg8b6RqO1kuNDuZ2mI7Ck7OPH1rGb245ZK7
         TKQ2u5V8Brx3wLu737elO6u0XTpa8dI83PVLPad6nbst2ZO7gqEtvLVEPLwWO4s8
         vgmgPDJ8Vr03Wvo7CEKnuyDfmjuDHrO7qqpbvKk5yTxAudW7H0wkvKfm/Do8vbM9
         0v4ZvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgV9a5uprcHryykjw8u1crPOo3rDzxBwa9
         9QucPMihVTsp2iK8/LxZPYIrHbt219w70+HbPBWTa7wq/qi85WRVvO9W7btDDaM9
         cj1Su85Mj7ydBFS8ZHQ1vHi9wrp0wG27JlIDPGMhgTzaX405EqZuuwRqHj1212g9
         +ovnPKiyzDx7W8Y8TNfhPMCPlLy09mg82JsPPLgxvLzHjco8RSCFPCS/ITwyC4s8
         /DCBvIXPdrsZwmU9+d4iPNkSCz2odK48i2RWPGNxqDyP1UQ8KxdNPDdBAL09S7U7
         hYbjO/dFWDurqhM8ZkxrvAZmQjzjQB89HKCQPFJ6mjy0maA8MQEWO92U2DtZJc48
         vMVaPFOlNL1tWSW8soDtuz4OG7w818M7xqv9u/PZBTxyEWm8aksGPIsbXzwKjQM9
         TINxvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgDI7BO0vWF7zi8ps7df4MvMArILyiwBk8
         yAWFvIs+4zuiRau7RwlAvJL1TryU3kq8fjecvJ3//DtC2nI8xFTzu8LyFrx3xg+8
         vNW/ux7nEzwx+Ka6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrybqwC70TKvvFNVyDsVrIm8+ZCcO6lwsLvehEO8n/FGvPzaP7wxJ2C8
         7mVqPLnygrmS2/s7fmymu7NgbLtlimy8kXqaOykgRLy6s5O8AIQFPLlPGTksgWO8
         CdX5ulJ0fLx8gpS8WHGkPGybQbzpkpU8ThZ5PKd6nbtqs6W8tRhfu7kgALx0ina8
         qX2JvDuj2zvJQTS8pGYqvCeFFbyCnaS62feCvDyoejydmcW7CgEdvLSBXru6//E7
         /M1MvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgkw2XvAlGVbxbAfM8df4MvMArILyiwBk8
         cF+FvMRtyjsriBe8XvBAvAfNNbwdqg28W7W+vMfOFLqXV6I8xHQEvCJSAbzJY2W7
         Q90xvBxzhTxh0rO6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grz8rkC85wnTvFNVyDtyr4C8h5gHPDZqq7sR8TO8ovH4u/zaP7wxJ2C8
         7mVqPDdqlrtFRaw7OfTUO7NgbLtlimy8MM7Yu3yrIrzpbZO8KPbsO6naaDq1/GO8
         V4e0ulJ0fLx8gpS8WHGkPBrXK7ytTWw8de6JPKd6nbtqs6W8bd2qu/pq47uAcna8
         weRhvO3HwzulhzK8mDwHvMQLkLtFEwC7Y8h9vFonizxLXce7oX0pvByUWLu99mg8
         kfTLuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgpln9PFnuy7tFo6O8df4MvMArILyiwBk8
         KHcbvO5UOTxpViI85eb9u0/9OLzYmAC8HSO0uloLPLyf2De8Fhl2u8fgW7rO1uQ8
         tVqKPD1K57torL+7TiESPHi9wroODa+7vqYrvLS1CbzaX405EqZuu/zqZbuVyQe7
         dfsJvBS8GrzQUtM7I4otureYaDyvVDy8qvP8uh8/0DuHnZK7qbXOO6pXQrtT9WK7
         RsDJuu8Qd7zpkTw8c3LAO7NgbLuikBU7u5mautV8sDte1VS89YYBvK9oNTw8/jE7
         uJ0iPPuuETrLbH26vWfuOaWegLys9Us8DFHyO6d6nbu+T446zIa5OzvrBDxY+mW8
         xxqWvEkWEjwzcv67lR/ROSEwpruIrZM6VYtLuvu5SbybnGQ8KiGnPDM8pzy6//E7
         tkgYOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgnh1ePCaQmbyxEAc8df4MvMArILyiwBk8
         B0M0vKM5rTy3h/K7KQ7LuyCWMzwDxaE8oOKJOx/QNjtMnQu8OI/au3/5HTxmVT48
         IFpUOnL6h7zCTe66o3TfvEyEDT1vhnk88n3zPLS1CbyPOv08EqZuu/zqZbuVyQe7
         /zs0PBS8Gryeh7O8nyQSux7ahDy6q228jhKRPDhAO7z8cDO8xzFpu/zaP7wxJ2C8
         7mVqPGeCdjpFiJg8XxsROrNgbLtlimy86SuuvHlBArygMpe8a5quPJiDGLyieYK8
         /K2Bu1J0fLx8gpS8WHGkPITLx7pJhdU84CmNO6d6nbtqs6W8SWGhOhtUdbzCXl28
         tK+7PKM7WrtyDyW8UmT4O7xJUjxwHwM8TOZ5vJA6kTzcpjq8ix0xvBwPbLv6HzG7
         AzL3vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgPUfLOxsJA7xu3047u1crPOqRCD2CPQi9
         L95KPMTwwDt53rE7f6TxPAtj/7o9Y0k9j3esPKUKbrw6qZW8+mo/vFxoV7zIVKs9
         ssaPu4GHmLwmlE+8eXu6urjWqruYzfq6yENMOoIf5Dzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBHDHj2hScw8JaTAPNK9grvgZIg85T3gO8J0brtCJeE7WKR/OzYmNrtDkp07
         n8B0vNiZL7xdpVQ9b/wavLNgbLvir3w80IiaPGA26zv6FY08j6XYO9wKmbvwGOG7
         oOfIuyFPGryLTO27OiWNOqjtIrwbL508HmAtvKd6nbshi+26zdwyu5x3ObsjYuw8
         CBsFPGuNBb2YNiu86fEAvA/8D7zIDaS74OD/OiabyDvh0oo8jvZZvJgCfLyq6Ca8
         pVYzvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCcRQPCzi4TqRZVG84I7UPOqRCD1FseO8
         0EevOa0V37tkQI88I/z0O3MMBj0KCi64/EI7PCNKUby7wGG8vAqju5J+Az0n6f88
         mGDIux5ydrw980K8KWKQvKvyfrnhOee7+1A4PU452jraX405d8LGPOub5juVyQe7
         7T/Nu/WAjDzkvaQ8/z4ZPI8NAbvHOqA5/YKPvLgUwDwp1hG7+MqoO68VNzzWK348
         7nATvCiXM7w7Vxo8y6+hO7NgbLtpqAw8zUa/Oh7fKTud4IE7ujGIvFtZkzxHYmQ5
         uKvVO84/gbvL4Eu6aMmLu960JbyP6sI8tvoVuqd6nbuQy4M7bXHnOkUbzTsSgPw6
         oBu/O2YekzziDA67ICmiu1WXILyrIcm7/z3tux5DGL1jRY48vuuFOZs+OTzpZ3k7
         gixUuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgDBdvPIT1vrtcT9C7XYS6O+/8kjyClwi9
         O9K1O2r6sTvg2mY8X+pMPDdtzrt1s6c8Nw+LPKMJZ7zEKYm8d5RQvMiRc7yiN6k9
         RuFku1xTjbyZz068it43uPAegrsGmcY6geKeu4If5Dzb+r+7EqZuu/zqZbuVyQe7
         dfsJvDOOAj3UA848PmWlPI8NAbtxcoE8cX/QO2uIjTvsn947elxPO//62br3g607
         sEK2vMn5PrwDFDk94RwgvLNgbLtfvrs8E6eJPIUP3zuIqoo8BE2qOn3BBzsmoZC7
         h/FZuxNU5bu7onu7mZrLu8NkDbwitYk8hJkSvKd6nbvt4pw7yO8Bu6pykbrYsgo9
         YH/YO7MHVLwppZi7N2zhuuLpBLwTulW71x6Au5BbE7vHW0w86qiqu4B/tLnFGnG7
         5ei6Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAge2qYPB3njbv7sDq8mdykuwyeDLrHTgi9
         Gy/TOvorgjsrWYQ8mvkTvPUIZrvCti68OQv+u31/i7rkswQ60WIavOk/WbxJxUS8
         IhPAPLSQijzvUF07G0JQPLaST7zhOee7vqYrvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj1VV4I8Kth0uzZ9Rzx1+aS6GLssOnyIhzwGrfm7ZkRquzYmNrs9L+E5
         U+lfvLtYEDxqP2m8Q+66u7NgbLtSSK482qJ0PPozAzp1Gdu7lkwdu2H8OjxOXBg8
         4wlQPFVrkzxmsKs8D9SpvPhFgjzWmF28tf0qPKaZpTsF5a8899xnPGEqYzyh7wK7
         LOHnujEUnzzf+BC8efH7uz4OG7wacGQ8K59bu8624zoef0A8iKw+u0GC4bqTNKO7
         v3T6Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg61wDvCuAWjwuAe67uP6ZPGJqLj2t9Aa9
         msWCu1Fxwbwq2ko8tiQTu5DoqzynZgs8eDG+OxYB0rvc1MA9BlOAutLJG7y5E4C8
         C61AvHq7i7xzdz68WEyNuvjvEjsGmcY6yENMOpGK/Dvb+r+7EqZuu/zqZbuVyQe7
         7T/Nu0waAD3zY7E8XU/xO0kehjvkjtK7tZyTvL7H9DszZ7+69sKZO32YjDt2PP07
         aLSwvKNnnDu/mmO8y/Hju7NgbLuucaY8qTCgPM+sBjw+wuy5ws3MvC4yVjyNO/47
         KlHKOxRaoDsiFgE8Zcx7vCrYoTxgDYG8Pu4IvKd6nbuwXWs8nm8ePLuWFTyHGO+7
         HuYOvbKinTz3ado78WZgPPzt3Drku1A8AUHpuw+Ivro8kp+7Qd41Ow6l6ztG6wa8
         R9uSPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgv9bFPITQqLtjfXq8GoStPNro9zwiyPq8
         jGjiu2olBTypfxw8S5oEPIOLGroSmTc7Sw1gPGVEj7q3UWo93GvYPMj4MbwGnmy8
         A09GvHBnfryXq0O8t4IkvAaZyTwqplM72PPPt3KgsjzaX405EqZuu/zqZbuVyQe7
         7T/Nu5hPnTz/waE853pjPDZ9RzwKqsW7wAggPHBjXjyYzaC7MaUUOydTD7rmljs7
         zYBqvHK2PrsBJ028ueqRu7NgbLv6XBg8QNNWO2JxITt2XNi7EyUKPJqCnzx7lS68
         M254u/ocsbtqbi85MGC2u6KuiLtaiwS8DI++u6d6nbsbi8w7P7wdvGWhfrsq8sG7
         eoVfPKIxmzyYfcq7xaiwO75lFTxNMz+7ipmNujEKyDsNYnE8E+kyvFnqQbyQPSy8
         /P87vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgRb6gOzOn7DvHqUK8NlIRPe/8kjzBShK8
         oB+vOOXehrx0rpA8k/MCPF73QD0xWY88WzqlPABMdbuXT+q7sp9nOpXF8LucOhe8
         ZHYMPNBXjDyFl887nXAUvSn3Jj10qhk9PhyKPAdEQDyzBWM9CCLdPfzqZbuVyQe7
         fDDEPDqjgTtLGve7uMiJPLeYaDyHd3G762cmvGBZRTw9TuE8s1vZPNssFj1ARQ09
         JQPSvN6HGDw2qKi7L4E8PCVbPj3GYNQ8I7hHPEzFxDxCJ7M4IEczu8BkfzwvzrE8
         N+G0PFdGpjzddLc8Fu6UvO0HlDs0SPM5QzCKO/z3STuoGag8AV2AO0y/rzyLvV+8
         eMqjux1F0zt1e286MyQ7PPzt3DpJgMm7Gc3tOpfeA7x1xEM8vmcMPbeNAD30+yg8
         +pPNug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2RSfPMR5mLvPiUC8Go4tuwyeDLpBsgi9
         NOmuuv0fqDtcf2Y8jEACvOIyKrzYhRy8nNm5u6wLnbuhHtS7gdyMu5gv17t3MPy7
         ighjPROkbrpdz9W7i6o5PAl/ErzhOee79NI4vOltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvFBqwTz+lII8qiyUu7eYaDyFcJi7w/XNO2KtWjw0g+O7AgWbu9oTyTlDkp07
         QU5svMmMCLy3dXy6UT0lvLNgbLuzGAM8hWRxO7ucKLt/0eq7DhvROrIrgTy9wxg8
         a5qLPN2HgTxFabw8nyukvCbl+7rdUkA7jbHJOvz3STvEBbc8NtKRO0R5hTx6sUm8
         yUkgO0FTFDxYni+77TwkPHQIRztCzLM72hu3ui2CvjtA3GU8VHlyvEReALzEkyG8
         Nmmpuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAglm2UPKq8q7sHASS8VXmGPOo3rDwI9AW8
         WYuVuybcwzt0uxc8gZUjPD+68Lt/XRU8bzcePKJu1rsF7nO8QWUavBjZT7ne7jO8
         YBfWu6lDdLwzii09Te9tvI7nmjtszoo8M2PFPE452jraX405EqZuu/zqZbuVyQe7
         8IiGux2KiTzChO46Ry1bPB7ahDzi0by7obF2u+pRVTwd1DU7ZnzWO8ayHjx5AJc8
         P7XavLy3Lrzb3sa7N9MzO7NgbLt4lvU8IEoePN7f7zsElo+7zIlSvO+ixTxLVh+7
         V0+vOy3/xzun+UM8OSqdvChUZLyXoKI8nrw7u6d6nbsQ0II8RtwVPE7ykTvdgDa8
         60vovCl5azzdRm85+EFZPNTuGjx/tfi6vhvGuF8b9rhN+1I8vGEePE3pVTwtN4O7
         vnxNPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgdAkpOvnWq7u+OKQ7df4MvMArILyiwBk8
         2ezzt5EVDbuObNC5yeMuvO9GUbzIGi68krNGvBBM6zux1OE6N3JmOn4wLLwHFgW8
         e/4rOzmEFzwxzvq65I1bPLaST7zEySu89NI4vLS1CbzaX405EqZuu/zqZbuVyQe7
         dfsJvBS8Grxpi+M7vRFIvN9nlTxonZi7HNbnuJXAZLtbuWi7oaXXujmoOzyjgR48
         HkobvGLpAD0p4Bi85AoJvLNgbLujhuw7VsIMO5kUBru5+am7Xn93uy1l/LfGPEo8
         lAgQPCrcRzyrc9g8TmXVvIeKgDwuM8E8KtYjvKd6nbuhReo8ozuhPOpKQTznLga8
         kVzcu2NGLztil0w8SdVvPAmnoLszgo48yp6gO8IswTpJUVG7qX4hPHX90TuQPSy8
         WLuDPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgKZ6nOrLRKLwNKyE8df4MvMArILyiwBk8
         i+Q6Pe0v0zsovAu8kWM0vB2NRrw+Tyy8jph2vHhk3bpFOz88v8JBO9jNyrtjvpG6
         gmVhu2v/STyCXdK7yDNhPNI2O7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grzq36W8AF+dvPCVA7yRziw9NkB6O3ob1LuUSRM8AAGJu14KmLuDLiO7
         YgCXuTYJgjs4DSi86rDZu7NgbLtOjz+7ySsBvF97ArxCKQU9XbgYvEQuITtlzY67
         eSUHvKtGG7wXjwC8CEvuO0QrA7uVllm8tBwRvKd6nbsafsm72YaDvPn7PLwIqiM9
         cCbSO/Uxn7td/IW8SEWHvD4OG7wUtMy882MBPdfK77rthJO72e0PPP7g4jvzgvi7
         kIsrPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgU5U3vFaDQLz3DbU8df4MvMArILyiwBk8
         aYQVPQoD1Ts98iC92AsyvHhxQbzuBiu8A4aHvDl0BLza58M7f35eOgmSNjvb3y47
         EMQIPPlgpjsYeNa7yDNhPNI2O7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrylbTS8oHu0vEkehjtnjQQ9Kd4+vPODwbwEJT07Fzzguo9V+jvmljs7
         2jceOoKgTbyx0kQ8T5jDOrNgbLvWo6y7lGvruwUD6Ls8gug88chpvJILaLwobuU7
         Rm/jOxuNFToTiJK6M+fbORaNbrwAtig8ejeLOqd6nbtr+HG7LUiCO9kHyDuu2fY8
         mAv/O5TBDr2Q7Ve8iNpbvGav87sTa0q8DX1GPKWbhb2imPo8Q8HAPPY0+jyPIp88
         lcPdOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgMkMSPHezGLrQKOe76BQbPeVyxTxEd4W8
         MwiJuc71iLs1P0A81hIjPS6rWD2LjSM9SykRPV6ZbLy9bzW8X0p/PWYGDD2EGiS8
         C/5AvIO5iLzd0lS8iBrlvEuzljxvhnk8pnIcO2fNbT0j0pg82KxVPVULkDyVyQe7
         O88oPc+xxztPP648WYThPLeYaDz9H0s64X31u4a7Gzx7iSc9/pMDPQrvBj3ZytI8
         DlaCvEk/UbxEmSW8yvSOPLNgbLtIB148tcERPGAg7TwAYlU8iQX6vJqTtzxRjzA9
         WhoGPdTR/jz9FMU8ibOcvASGHLzh7iU849yNPEz0ADwNzIE8bYeePDUh+jxaKSe7
         zBlOvceo4Dzl/pc8yJXaPHjKBDzH5gq7HMxlPH5jT7xtULw8TCYcPRprAz0mdrQ8
         ojErOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgo/PWO/DqQ7vnjSG7zAtuPeVyxTx/mZ27
         +lt6PIVT1ruaW448aTssPYp4mj21Pks9QtAGPeIzVLxvUx+80KSPuwiEHzwXJ9E6
         u2+gPAWVmDxFO+O7G69IvVmFjDzn+Hs9ao/SPFhOPD31nIo9CCLdPeub5jt212g9
         +3w6PfiBtDob2SK7ShH8PB7ahDwaEYs8+OoYvDcEmDtiFi09F/EXPdk8WT1nTAU9
         oXySvAo6MbvC7Y67IzIhPQQJEjxZxYY8pZtHO2AECT0IY5A8PlFavExeWjtYKuo8
         o9utPNVx6jyFULk8LuRNvMEAHLyL2Zo8uQdiPKaZpTvnJ2s8+iOgPOODpDxUEQE9
         +h18ul5Qobw4BmQ7AqY2Ofzt3DrzyvS7kV0TPF0rSLznYXQ8FqddPJGgoTz2zok8
         +tZwPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgwF4NOxQiqrsio287WYGgPdro9zyIYoO7
         k2EiPEd5R7vjKo07S3EvPQvhKj2mUT49LJcxPR1KWjtk3WW7OzyGPBKZyLsHSvy7
         PAxSu+uz2rvji7I78SdRvUuzljx1BtE87gU1PTGf9DxZBss82KxVPaBk5j2VyQe7
         TNyNPbEfwDnIRBC8iCQLPd9nlTxbKDM8TASZvAaajDzR7xI9P3kWPQfpcz29OBs9
         E1KIvL+OA7x/kqE8CNgIPbNgbLu9ElE81TF2O2o6Az1ISU48mEmAvN6Jzjv6ge48
         ymrCPN73Iz2Qxdw8cURkvJZ0GLy2JZc8+XyMPCUIVDwzVXg8G89NPC6esTy0FIg8
         37G9vIvOazvOpxI95EfrPMVj3Tzsc1O7McrFOx61Dbwqkwo8OphVu66KgjuNB5I7
         prz5PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg4/qKOiOBEbz2fws8jzMWPeXMIT1OEwi9
         G0+GPExnFTup3pS7vaTcPBEh5boMU8O6F4DePEj1eLyir6a83ZJVvIi1Bz0CcV49
         rVxfvEbtqryDkFe809wevIGO07vEySu8q3SkPJGK/Dvb+r+7EqZuu/zqZbuVyQe7
         O97VPKRPYTxZPc48EkWqPKH1pTxajnI8YUm1O+grEjpl+RU9OrwKPcPxNj2BITU9
         fH4HvbKdwrm8PQY9k2SMPBuVrzzbrLU8HeGgPOZ/AD2pjgM8irICvB73LDyGdf08
         dyX6PNe0JD1fMC49EAQPvYb+h7qs1bA85hsQPCUIVDypWxk9WCPVPOsp/DyaPCs8
         hdK0O3R1VDu4C0E9E84cPa9ouTxQYQc8qAFTPNwOubo9Yms7f5qDPDJMljwriLi7
         6YYGPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgAdlKPANUrruAqaO7df4MvMArILyiwBk8
         rIIMPaZwJLs0F+08BYIcvKnUMbzJLy+8hF6IuqtZILwoZ0K74Kyau2NIRzslfgg7
         pvBUOx73NjzM0VI7AAGoOz0/MzyYzfq6vqYrvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grx1cIS8ptAgu6H1pTz7n6o8vlHtOuSbiDwsQRE9+JLjPBgKujxBrvI8
         s9qivAQEg7ysyWG7/FRIO7NgbLuUisg8RkhePGC92TwBP4s60R92u2sOETxlrwo9
         +MmcPJgJqTwTXN88YhLpvNztjLzs97E6q/Z1u6d6nbuwjwI9+hq+POqdtjwVzgY8
         lxeeu9n1gzyZUWM9B8EWPTH3bTzRpsY8FFtOPF0QZzsMHZw6Kl5XPEHl3jsUjIi7
         P8qdPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg538APJ6sujpHNQe8HPG+ugyeDLqpPgK9
         tqs3vCvj+Th5Ek47lg6dupVKVjwObau6SnELPCBkEbv7FTO8lvsKPA2dMDx0CbI8
         UhIqu7QLlrztlR28EGZGvFjjHjwyQyU8EOB5PE452jraX405EqZuu+ub5juVyQe7
         ETgbO+tIlDy/+eO7Zy8cPB7ahDyEODW8yjfGOjwSLjvbsdI7KmpvPKolejxYEoM8
         vx6IvDIBZzzxGf67pX0TPAQJEjxX9Yw8DKuJO85FXzy3TdC79VdXvN9lUjxRkK48
         VNKHPCK0Szyc1oY8XMWRvAz1azwyWBA8Xd7QuqM48rqjzpY8YSiIPPF0lTypk3y8
         L5HSusurmDvAxg+8dtGMtaxmx7uLP6Q7qkVFO3QIirxDkaU8EYW3PFtfljyNB5I7
         vMqPPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQTMiO9HkyrpX5P25vAa0Pdro9zzhdNo6
         vl9yPPiAZLwFol48+ckjPSo4LT2/t009YCQzPR71vrve6Fe7is4CPK8f2LvSU5y7
         qF4wO8pNQjxE5487F4NjvfjG0zwOAoU9DRT6PNGOIz31nIo97CMLPkUAkD3EFe09
         G6YxPeLxHbrnAmW8nf8FPd9nlTxQVTc8N6zZvE+G0zxCfwQ9ahTgPGaDKz1YEoM8
         XAaVO7OFe7wvDuY71UNbPCVbPj1F8jG6eT7MuzZ1xDz6V6c8bFu9vEs1sjwn1p48
         iqiDPK+NYDykT5M7Jfm8Oy+xqLyc4Q09eQKnO8jhxDy0R0i7jEmpPDJwZTyeg8s8
         gG6yu6zyGLxl9448A5CJPPMdm7ubnXM8LbFuPNaBIr2CvVU9gs5bvJ3307vLeAa7
         RCCuPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgP5+wuufA9bv3YxU89UwEPO/8kjwnQQe9
         HpJduwQbiTty3Y+7LpZdPALvjLplvw49kIylPAvWJrzHu5q8929hvCnHM7y3I5M9
         J5IWvMZjnrwdp6C7EGZGvLjWqruYzfq6TvnLPGMhgTzaX405EqZuu+ub5juVyQe7
         ETgbO8PB1DyUuqo8oOKpPP8BhLy+GmU7SpyBPI2IxrxmIYQ7eDV5OzYmNruPoI07
         QRR0vFJXT7xptns9vWA3PLNgbLtuu4M8EyEFPGnFhzvdeMI7YoOxPKWq17zBG7C7
         OxW6u5p7MrwR3jC88CkRPAFpFLzin7Q8h5oGPad6nbtcRSG8/BFUvOix+bvdHMA8
         n3hgPF4FQL2hWAO8VRUavFWXILzF5DQ73FBpvOcRpTyJAiC8f3gyvGfEqLviNCY9
         p+VIvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgUhSbPFoJM7xpG5m75OdlPOo3rDwtpXq7
         koIsvMsDYDxGIlg5LbRaOv6DSLugYcg8IW8iPD68KzscT328DrTDu+GZwjuslpY8
         Xm1YPD1gOLycHiy8mygqvPjvEjvp/6E7GM2+POltj7sj0pg8EqZuu/zqZbuVyQe7
         dfsJvEkpoDx/El68FrUgPPCVA7zBcx28L0AuPBggarr+cBo7cR5CPEv53Dr3g607
         9fCYOiJANLqBWhw9k2SMPLNgbLtEBM47p2gPvLsgTTyViJG7UYZJPEo5GrxvFwQ8
         jCZTPOdWVjveJBY85n1rvNhLIDtI6As9KX5mPFA35juv24w8O/JnO1yxczxcfwm8
         ToDpO2uQHbzeSGA8a8ONPG7oDz3xKDI6tKNpvBUTVTyPnJ47znD6u54nVDuTc0a7
         kNQDvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZ2L8vMRddLxyTC09df4MvMArILyiwBk8
         pq1/vOQ63zvZDWG8ErEFvNl/HLx6G5Y5p6DCuzmrnjsCEkq8+mU1vIf7SrwCk0a8
         UY9avNSgZ7wPZCw9sizcOgl/Erxbsw+8o4dfPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grw3WsI8g7c1vNn0xLsS94W8uqM/PAX4VLxhuye8LdIPvPzaP7wxJ2C8
         7mVqPAyIurjOe4k7a/8nPLNgbLtlimy8vOOQPM8RDrzEgYq8eNzUPFCOpbtTbWG8
         i+I8uxendrzfE428JqeaPN9H+7sze5M8YluHPad6nbuvQpm8OWssvJHVPLzTKXq8
         O5R0PNJ35bvXlUG8PnsNvAypkjxYeq+6Q6tmvDBCuzwSfAq8w4MXvEv/TTrRwIc9
         +SQ7vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgcwjLPNDnpbxEeUo5df4MvMArILyiwBk8
         oAlCvK0otDxOB3u7oKLkuyuUtzklUwI7Uu2guznTkzoT02099qUzvMyJQ7z1FFS8
         X6dEvCYFNLwRXDw7m3RIO47nmjtL0lC5FIqEu7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         8IiGuxS8Grz1LUQ8FjuTu9K9grujGCG8+kqlPAP7Ibxo4AA8ZurjOzLAhbsTYG+4
         mZuouVdOgTxIN8e82KmHu7NgbLvKsQO7ugT8PESlGDwProy7cIDDPPRJP7wa5Ck7
         FfCJO62EwrtPrna71mTwubl+iDtdm4C8aKy3PKd6nbsWZrc5DIx/PIGzGztiLpY7
         XIaIPJ4yZbyKZrE8CZlLPJX5hLsJfAg9aMVfvEfwnzyeovm7iWrGuy/79zeTNKO7
         xIezPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgSRoEPH7kHbweKVg7df4MvMArILyiwBk8
         fNB+vOW36Du8iZa772oZvBx6SbzoOD28R5A2vMLNlbpEzfW71RpDvIcUa7xjZmi8
         Wu07vNqR1jrTqyE9oS8BPLjWqrt0wG27W5PTu7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GryKzKg81XGnu7BhJjw1yW68St7mOxVD2rlfaxG889oJvBXwBbyvbhC8
         cKXwO0yDTbsu7+y7jbsQvLNgbLvg9uC5YBsJPK5awbvcVpO8xclNO0ISJjsp7Tm8
         Hoifu8maJ7yAjmC8tNl7PBMoR7xw1hY7OuSHu6d6nbtIAlC8sXL+OgFskLurum28
         hE9cvHym5jsBLgS84S2Cuw/8D7yBtEI7Ms14vHkPczy1PIS7Sl0lvMZaJLzzgvi7
         QFziOQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgc/lXO3bVxrupcGw73XAMPeXMIT0RiJ68
         Wnm4u414Wztm4tu6H9SBPOO2ojxqio08qSG8PPFOK7yyyFy8JGi0PSP9EDzhiV68
         hdxAvARBMrxIzEy8QjnzvCE9tTxA+8I8AAM4PHhGgz3b+r+7EqZuu/zqZbuVyQe7
         vIKyPL5sdjwFM4I8jg2tPLeYaDw2Oy68m1bnO/+WLjqsJA+7uKUvPAyaGDxVcy48
         wCtouxx7Pzquvn28oKFBPLNgbLsNANM77orQO28TJzz1kVi8BcRdPAIzPjrJU0I5
         G9wlPATJDjue2Pk6qZ8Qu9LBsjwatRO8u47rOad6nbs3zC87q5sRPPxbQTy4xXO8
         vs45PG+x5zs9I/i7m01SOwAZBbuOS4q7id1Ju4q/nDoG1Ve7NKPFOxNWgDw+Tk48
         aBK/uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgc08jPAS+sbqVj+m7mdckPeqRCD3Ds9W7
         qZN2PB+XFrwF6LQ8KvOvPIl3SD02dUs9DZrTPCShk7mC/o28CeNPvHv/SDxDELQ8
         cbuqugbMHrw4NEu78q2bvI7nmjsyQyU8L+sGPQdEQDzaX405d8LGPPzqZbuVyQe7
         8IiGuyJ5GTzfrki8yWbCPKH1pTwamg48Iq+BOx1nxrhKT+c7wO11PO03hjxYEoM8
         WNeGvLKLzjsIUNs8wtZcO7NgbLvpDb48gkQvPCQfgjwQdsy7A05FPOgXyDkxo8M7
         Ueg0PGv4Fjy4+i88v2BmvCFyvzwDxRe7iaStOqd6nbtWX3A85ipkPO6NSTzpHQu8
         dPd4OyxqgLq7qq46CO1qPAypkjwmcIY71HrePN9F3TvB0eE6mfsEvLvykrvePhy8
         w6OqOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7JzxO+7DELwEREc7df4MvMArILyiwBk8
         6sWAvFCY3zvh35m7Ed47vIOMPLywdUy8W7qWvEXNTLvn2IA7c70lvNdd9LuvBVe7
         3OtDu5H0Tjyq+hc8/+dVPO7aJrzEySu89NI4vLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryMfBw4/oZevKH1pTzfolG871AgPDxIaLn25Is7BzMbuo7fBju2XXs7
         nE19Ov2iF7w9Lau76rDZu7NgbLs1v8Y56I0NPCrVezj97Vi8I7p4PAfRRjsec/47
         Q143O8wcC7ohtX45w0vMOj2aY7y7FiQ8f74quqd6nbt4x/K5EXnEO2X36zrdL3O8
         2tATPP5y3TqOV0m7I4pKuhWGR7uW/7M7bM8RvICcSjysZBG7RhEEPSz4dTxChOi7
         pI74Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqsSAPJ4cZ7yDjb86u1crPOXMIT2TnQa9
         JtbzurYdqDy7W725QbgVPXFC3TuDQ5w7/Ei3PIo4e7wLh5O8BEEfvM4ElT1tgkY8
         ypUjvAg9mrwSHFy8N4+NvFjjHjwyQyU84qCxPJGK/DvaX405EqZuu/zqZbuVyQe7
         fZdXPPD3Oj3c4ck8ge+2PCURxzxff8y7rYWTPL9TMrtSgcU8oilZPEv53DovbDY8
         8nqWvGyQm7yGXc48RXZ3PLNgbLtLK3s83KlkPNISSDwzT328ING7PM38YLuUaCM7
         BSjKuv9bBLwNC0+7woUXO+OUSLzmaPw7//bwOqd6nbu1S0m67OQMPABKgru82j68
         kceRPIJU3DpnOty7Onvmu38Zs7kdULq7wyRZu8xnvTy9QCm7OmJmPUVb9DzKx+E8
         CagTPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgOXWWO3wA5bvreGM7JfLyu5Zr27uiwBk8
         GTIBt7DPITuaJLw5F+aiu/CutDorJRM88MiRO+epO7wY0oi8dBTau1eEgLtWqSm8
         KLIGvBAuA7tERTA96q0EO9I2O7x0wG27T2NUu7gGt7nb+r+7EqZuu/zqZbuVyQe7
         fDDEPPD3Oj0MgJE8/gKfO/bMRbwbQaq7OBG7O2pwG7zd94c7mgRePGqmGzwCTFo8
         RmpkvGXUl7x025i8s/8EPbNgbLsbDAo9THsIu9M5TjxjH5W7w+kgPEqBfLz4Ylg8
         6yihPMMbhTymCNg83MkXvf8Op7z1ud+8lKfyPEc9DD3NUxw9RjaSPAE4rjzUR9e7
         5LG3O7599bsd5dE7vIyRPPkeMT1UBOI7hss7vFiCGzxuCqW7MvnAO9wKiTzApTM8
         t3AZPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgx8GOuyKKA7wg9Ug8df4MvMArILyiwBk8
         2PWaOp9lhDor+Qu8RE6Hu7NyPLiEfE27cJAQPDAzVrwLs+G7y7Lau7ZtUD3/xRm8
         a5wNvIv6J7w3dm87mw/Yu9I2O7wODa+7NgPWurgGt7nb+r+7EqZuu69v5jzEFe09
         bAWFPRS8Grx7Q5W7Q+2WO9n0xLu4+Hm7/qKlOwBdHLwjWdo7TFF2PJfwLTwMBJM8
         MiRHvG7tfLwgupu8ryMzPSVbPj2ac8U8t8UAvFUZYDxg4gm8MGEKPGmoUrxrh5g8
         f5/CPPQO/Txdlxo9yYYSvQcnnrxREgS9k8UmPcdkRj1Hlys9oJeMO9oVxDx4p5+7
         oNGXO8WPjrvq+Sk8RBKpPG7MTD31fA07lSaruyblvTsz6F+8hWVHPEH9kjy9ixM9
         gqHvuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg8MIxvOMjVrvemVE8jzMWPeVyxTxSO9a8
         cZYFvHy0CLuCpda7/GEuPCgl5jy88qE86vifPHmVcLwU+YC8BFCNPE+4fD2tnGq7
         6q48vBE4nrwk+Ay8o3TfvM4Agzq9LNo7P8hIPXKgsjzaX405EqZuu1ULkDyVyQe7
         ETgbO/UX1TtkQZk8GGOfPEkehjtpexm8ryyBu8sMvLsrIBw8p6OVPACpwTws8qY8
         DaOQvJ+LZ7wFoMa7vWA3PLNgbLspoTU8D9CDOxfAmTxWrzi8e+IBOeHNBLxm61M8
         Q+KzPJmk5Dx/4wA9yX2/vLvScbysqMS8TXEDPSbJujyGFv88vw9yupcXtjzabRK8
         3kr7O0WULrxFFj08w+ekPMuaBz2RbUw7O3dVvAL6oLzAqpg74u07uxsdJDwmW6c7
         Ie70uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6ERSuxSaMbyQrWk8df4MvMArILyiwBk8
         2pqqu/mV9juIbiu83vTVOzoOtjvkKDs8NWlOPFIxs7t/gaS8FCpCvAORbLzffXm8
         eWZXvPtIW7yV5309U+mHvKvyfrkODa+7qo4kPU452jrb+r+7EqZuu/zqZbuVyQe7
         BlOUOxS8GrxynMQ88B5NPN9nlTxRdqS7C+HMOzN+LLyf5Do7m0wqPKBGG7z8fAC8
         FrztO8BvSrwzQII8iKzoPAQJEjw4Eae7Yft7PPMFETxZlbK7fwC1uy7Najuc9yY8
         hIiPPNPpATw8Xl08x08ivK9anryXKcg8jfKWPNRgeDyzCyU87DyyPPxNhjyGnAy8
         1xKeO2JmCrzxTRA8bg1XPIDIzDxu8RA8eivyO8bOebyZ2aY8Svl8O3f5jDwko1M8
         VvrePA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgnYtMPBksrrv+vqa7pqN7u1KwJjvXjwW9
         K2EHPd+fC7sBkOg8rTTAuw6AH7yiOr+7m4IsPPbEBT2fhMK7TpMCvKV8Mby61kS8
         3+KiOom9ALyioOC7t4IkvCIOLD0yQyU8UU4RvLgGt7naX405EqZuu/zqZbuVyQe7
         ETgbO/D3Oj3uObA8B9eCPEkehjtspFo8pT16ulEUDDxohqE8e6ywPLw5pjyZ7qo8
         bTgcvSqWhj0e4oS8ueqRu7NgbLujOgg937nyPKhuvDwVbFE8OCEPu8mwTzxoVcU8
         JQGGPKKPSDwaAiU8a8SWvIb7ND0jA2S8FvWOu6d6nbuX61o8v8pFPFLBhTzbIWQ8
         4cFAuwsQizwp3o08InA9PJX5hLteRBg86PmsPO3Qw7oWrXY8mnGpPDnumjz6HzG7
         lFmnPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgsByIPC8O0LocXk68gWJSPN+t3jxjrAW9
         qMKUuiDaErpK8ns8HL54OSIsXDxopeq7iBuyO0xDujxHxxI93MMkvNQYRbwSml+8
         c6EovGlXSrxeVAW8LAxfO0pG/LsODa+7GiIEvGMhgTzb+r+7EqZuu/zqZbuVyQe7
         BArbO5KA3zzZX7g8OEfCO1NVyDsNsIW7cxa6uw3LgTzz59C7KCkJu75PFTpaZ807
         VY9nvCUGjTt0JWO8X85Ru7NgbLtEMVY8iaBuumaIXbv5L9i731Sguxe5qDx2gTW8
         XxqLu8FzxLuQS4C7+cIHuqZb47tBlui77q6vu6d6nbsvwc442rl7vCS2wbuRjRC7
         gqtHO65LmzyxXE28hQdZvPhyCrxzlqq8xkCSu4e4kruG/VQ8VEjBu6sasboriLi7
         VmJauw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgsqvEO7ou0bu17dM6mdckPeo3rDyzKgi9
         z4eDPGL24Tl3v8g7w8BkPRiNT7uMRFE9zXHyPFtYeT051568OhtivLAkcLxYHoa8
         6QU7vCplhbwpNxa8/9qYvIpfZDtL0lC5oLvfPPlOGz3XptE7EqZuu/zqZbuVyQe7
         8IiGu93TgjvCFMk8OnP0PCtGBTznUYY8oL3WuUQ3MjzJzT49wwQOPWe/Gj0m2cI8
         nFjYvBMUHz1n9kw7XJaXuLNgbLu7Rz48sAtmPHipBz0m/2E8TFlguxQsnTzYdRc9
         DdjlPKa5pzwiDYQ8+Pu3vCYzGT1ufCW7Dq1wO6d6nbth2pM8gj1IPNtV4zx5IAg8
         iO8GuzhmZjwpr/Q83QD9POtbXTwAbIs8dRwJPdbZG7vA9sU828A2PKhjXjwNpyM8
         dMrCuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgyQ7IOvccuToONTi7pqN7u1KwJjvbdwe9
         Ezc0vPX6Irt7me86P1Iyut+0qzx8Ev06zSNIPBxZoDwJ3Z+7sf2GuxdpBbx4M3y8
         GRYJvBxEJ7yB70c894LOvD7hoDxszoo8ao/SPKhEHzzXptE7d8LGPOub5juVyQe7
         PSePPPD3Oj1zBSM8W1sRPB7ahDwU6Kk6Sn0uvPq+Uzz7H9Q8W8fgPNxoBT0LRws9
         ov/wvK5Kzzwpa0y8yvSOPNkSCz0BvB49io0BPBmUxzzFBqs7qzwiu3NfgjygYLc8
         mViYPOl+mDw8o6M876eCvGG18TsIDWE60lqMOVN5kTr+IKQ8mKsIPJP7nTy/AZq7
         MXbyu98mTDxFCJc8pWm2PNsnxzsurVg7BtEBPA5tm7oPIgI8CAAfPdHX/jxVAtI7
         J9fFOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgjsOePDOdjbudwUW8df4MvMArILyiwBk8
         9yTTOSLuijvJMIE8DkksvJnYQby9tDS8C6VavFY6WLs9AGS7HKKdOrv707vL1w08
         wx+4O3V57Dt05ZO7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grx3yle8J09ovB7ahDziHOi6TwopOxsTijxp+BK8r48OvKTxkbsbSwO7
         E6roOfeAB7w8Kcw7kHP4u7NgbLvTfTy7xQdLvEowGbyotoW78zorvLY6ujy3mjO7
         lhBHO1r7fToo2rc7Y/7nu1QLWby1/I48zJu4u6d6nbuhC6o7cN5lOpJiHzstGTG8
         AitLvA3JOzwWSxM7WKtVPLm/GjvgVBY86bLCOsK2tzsPnSw8L5C1Ors5fznzgvi7
         W6B+uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgse46OziDsbtYJFg7u1crPOqDczzguQa9
         bd5dO5WD+7qWVws7H0VYPMmPsbp+3bk7K2yWPOfQbT1Ido28akhOvFBba7xHN4a8
         KKdPvNyPjryuXuC7it43uAl/ErwODa+7c/PRO2MhgTzb+r+7EqZuu/zqZbuVyQe7
         dfsJvOtIlDwEjso85tCHPN9nlTz45UI8W+Ubu3c0OTyGD0M7qb3fOzYmNrssJXA6
         hQnxu2XIUz0GX4u8b/wavLNgbLu0Kkg8Vu27PO+uKjzY2Cw8K+vrus4iNzw6VZQ8
         CqsePJqxkjuf/Ng7v8pEvKtYDz1DGbO7Er4MvKd6nbsgwwg8yV41PB7mLjw2PJ87
         id5BuyftHTzX+u079DyEO/hyCrxi2IA8dHaNPMmfvrmkoxw89MyLPDH1LDwSlRG8
         AE0HPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgWwOEvOMUTrwI0948FsgKO+qDczyGsQi9
         dgT4PFg7HTwCCkS9A85PPE22LTtFKS88hXNhPOJCarzZToW8HS8NPqE5Xrxqy3O8
         HYg8vPjtlbww01W8+hIjPNI2O7xbsw+8Kv9FvAdEQDzb+r+7EqZuu/zqZbuVyQe7
         dfsJvGPlIT2ncs88DQBdPNn0xLtGN548o1EVPClCIb1yj4c8X222O/OEUjzFDoc8
         W3ZvvOBvZrysUHa8y/Hju7NgbLvX/Fs8TOypO/cnLDslcmg8TTIiOyyf2rxUhQs8
         UmBkOh9IdTs9UwI8A+M3vJAO3LuMPZy8pqwJvKd6nbsS2Hs8DQJDOQXuHbjnw888
         PKBKPOHsQb1/34e8+hupvFWXILwD8fS8AG8yuxdCnjqAuQm8zFRfPI5ZBTyOhdi7
         UsAoPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+oI7vFBFHbxbCqQ8zEa3POo3rDxQsE+7
         Qj2suwa/dTtjxUq8pxL/POmNYLrCPbo8Yt6+PI1wb7xsvVC86VPAPbaIebwR8oa8
         LDJlvB7cobz58mw8mygqvPAegrsqplM7ytYqPFhOPD3b+r+7EqZuu/zqZbuVyQe7
         7T/NuytsQDzH91I8giDcPNn0xLswYLg75hu/O77bwrxgEN08GCeDPOq/pzxFx9Y8
         twPGvDJpkrxJtK28rjLuu7NgbLvl2sQ8wYaEPIHbiDyTKk08gaPxO/UyBb0H8Ba6
         vrSyu2T/9zpzZlU73ayXu2sKXbyCEp28d64mvKd6nbuXDxo86LsSvMtZC7xDa748
         rNJBPOe1N71hlKQ6KIUSvA/8D7zEBVO89bYfu8hoorqqv0q76+t+u3terLv46Ra8
         TWb3Og==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgx6ySOyLogzsHCAW8klHePOVyxTw70o68
         SAmaO1ZRnrw23JA8AdBUPfCU7jy9tYM893kFPTv7HbyKWMw9M0RLvJIl1Lv04ty7
         ulU8vMYdqryOo0u8vFdXvAX3Wzxvhnk87jq5uxdNfj3b+r+7EqZuu/zqZbuVyQe7
         dfsJvMw4MDzv9Fo8UB/5PIzOBzvpi5k7KgUCvaQtxzxCynI8KUBiPE5evTu8Vk48
         ZYOxvPUIYLvdwEW66tF6u7NgbLuFofE8G+mXPGCrfDzfK3K7Z3T7vJbgVTwwWUc8
         J2/2Ox7TPrkYsZI7uigSvES7jLslmoy8WvLLu/u5ObtBJUQ8is5jO97pNDzYXBS7
         7+/5vMJmlTygKaE8leoIPDed6LtalyY8VYH+uXR3YL3SCeo8i8PLOwoCdzyz5PI6
         4RScuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgw2Wru7QwXboxqLA7u1crPN+t3jyy3wi9
         p8eEu2j93buhP6K3wxUTPB+UBj37Ubg8FEEOPFV2N7xK15S8+l9IvBT1Yrw4hXG8
         4Z85vOfmkDtaOmM9f84vvIpfZDsyQyU8q3SkPNKLujvb+r+7EqZuu/zqZbuVyQe7
         dfsJvDOOAj09R708Y5s8PFNVyDsPrJO7SHGOvCar5zuE0So85mSDPAsiOjy/9aI8
         NnmTvMqbULzvjKe8J1F8ObNgbLt82r483ycIPLSKizxD/Yy7WrySvFGuJjxocoI8
         2y1DPP4XDTwnK0o8lmOCvP91IrzAGa+8/h63u/u5Obs8fq08lW4IPD8SZjyF+0G6
         262Wu/PMtDsbJKY83yBDPHOqXbtc8l07HJazuyUXhbwc97E7Wem5O8QbIjwzo7e6
         5y4HPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZ542PNBIyLuQrkq7df4MvMArILyiwBk8
         9TALPYW5O7o6O8U81IiAu85LzrtKMUk83O+dOxi8PrxdlUu8CNbuumEV4DyMczk8
         uOpTO7JGAbz6a6W7ZHQ1vAaZyTzp/6E7ytYqPKhs0bvb+r+7EqZuu/zqZbuVyQe7
         ETgbOxS8Grxu0bg76X+cO2KDtjx5EuI818Z4OQkTmjzdg6Y7Vq0NPDYmNrtaZ807
         wcP8u52xdLx5j0c8JVBmu7NgbLstihs8tTYdPP4NHTyxHK48U6ucuQJroDy10D89
         iVftPHpfrjywqQE9NjW/vKyzg7yVJtM74gDcO6d6nbsB/PE8AxM8PHVG8jw4Ho48
         KsJauli0fDyBjBo9rLTMPHQIRzuehAC8C5AfPNzlqDthsry7TMQLPQ8tojzzgvi7
         J+8WPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAglhQTu2NGLrzUkVg8df4MvMArILyiwBk8
         ZiQsPWEFvjuKC5C8LL5ou878I7zLoIc8FoiDOyq9YLyXf0a8uHfRu70C6TyhL+w7
         DGj0u/Yyxbpcwos7bjpAuni9wroGmcY6JlIDPKhs0bvb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GrydUGU74t5SPCtGBTydDfs8LEfFOnGDcryNdmY8S7YlPP/62bq2XXs7
         dU7ou+M8QLzFDSi26rDZu7NgbLvEi6o7SEO9POPgUDz3r8s8lwKxuw6AzLvhYkM8
         ILYoPFkgmDn88Vy5/aiiutGvgbzBIn48/udyuVN5kToTrzU61j1mPAZkPTyZHRk9
         cC25O2Pv57vFl1S7nbAEuyEwprvsXgY8vrC6PM9NjDuzymq8C6INPVRoxzyQtt65
         WlfAPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgU1INPdx+Hry40J68mMiAPd+t3jxynIq8
         oUxrPJ2CBj1Hfhc9fc3XPP7KVDx0ozM94EAGPWKbb7xwLYq8h0/Mu6uN5jzvnqA8
         G7KDPJPy8btLKDe8yKBZvUyEDT1Duy49DRT6PLhNXT0Qt6M9EqZuu+ub5jt212g9
         2lNDPetLzjpG0YQ8gPrwPLBhJjw2Q7U8B7FWPCCjrDwyzqk8NE/GPPLvFj1S+Z48
         jidDvOHbVLzl0MI7TRzmPCVbPj3l2es7vsN2O2CsuTxfO7Q8J5NTvFnyCDx8zbA8
         77TEPLav6jyc5Wc8coO9u3ISg7wQHU48vR6vPJDwyjz8VBE8Fy67OrQ+tjzGdSE9
         47SuO5ftk7sO4ga8h5ZMuzed6LtWz2k8/zeIuzuJhDxUPY08u8yZPF+KzzxbzKk8
         7i/Vuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAggn2FuBHGCLsEwBQ71698PeqRCD3e6uQ7
         QBODPOYZc7wF1yQ8s5UnPdQKKD1k4mw9LtEoPaDbPLwdb9q65GTIPANwjbuj8/45
         pFKbPER92zpZMAe82vk7vfjG0zzfHO08DRT6PDCORD2POv08CCLdPYrL0D3EFe09
         +ovnPE/GbTum33e8UMUPPd9nlTwLwVE8mmKEvFGsuDyRNSM9oM3kPNBu8jx5AJc8
         gq08u88FH7xQujU8iL4dPHOjcT1esbM7ktiCO8ZJwjzOMao8eLBUvBc1GDyQzLo8
         TT5wPF4FHDwDSkI7X6rAO1EJp7x/sB89O/EdOsJcjjzRccq625KjPD1TcjzlEdY8
         uXSVOz1NKbwCIsw8sNyJPFksrzkL1LY8raYoPLl+rrzhRtk884O5uxq9vbv46Ra8
         fv6+PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgeBOlPAlBSrzfMIq7df4MvMArILyiwBk8
         01wwvODhbTwwzSA6W4Hru4zeCz2Xkdw5d/bYu/9oF7wlqUW8BqUlvGNZQbwpede6
         gzgPu0BECj3R3nA8nD4pOj0/MzwqplM7W5PTu+ltj7vb+r+7EqZuu/zqZbuVyQe7
         ykf/uhS8GrwT23A8GCsCvIzOBzu9v1i8QP+fOz7zl7pJ0xm8JqrTu/zaP7wxJ2C8
         7mVqPH9ZNbzHRHg76rDZu7NgbLtlimy8WViOOxT4qrt5cJC8stvFO+7687obz1y8
         msggvGUaeLxEVJC8GMqZPKEONLxwdzU7hJkSvKd6nbtMNJu8VCyvO5hw1bssK1e8
         fwjvu+9gzzuS7O67RLtKu9l40rttqO87F29/vI+UOjxUGkK8fdQQvLVCC7zePhy8
         Aq+7PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgB668OwFELrxlv887df4MvMArILyiwBk8
         kTCDvOax+zswJLi7gWkpvL892LuPuwy8pQUnvHUNxjwr+QC8g/RHvEWKLLzfooK8
         y8UyvFRFjbtIkF08pgQ0PO7aJrwODa+7UU4RvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwujWE8so8EvN9nlTzJk2e8Nl5APGdRirv130679HXmOvzaP7wxJ2C8
         7mVqPMOzyDxw7t67h1hxO7NgbLtlimy83KIoPBlkljs7YSq8q/ZqPLCq3zqZfB48
         PKtKPEG6LTseXQg8wrERvOZZtTu5+bk8yjUDu6d6nbsYu088z75NPJdrezz6+2m8
         92JGPMki1zvXmJS7mPzpOyhRcztN9Hm8N3s+u5DlLDyjk5q78RoIPc/DmTwsQAy8
         S/IvPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/AmaO42JO7yd2AQ8XYS6O9+t3jxXbQi9
         bf4TvKhCJTzZRrC7wqV0OyxhxzvFG1080UehO1+V8jsasHa8etgSvB8XMbzml6g7
         1AA/vDc1abyk0sA87zYZvAl/ErwyQyU8u1HmPLS1CbzXptE7EqZuu/zqZbuVyQe7
         7T/Nu/D3Oj1pt6s73dQWPKH1pTwAps+7VLxqPB6hbru4y7Q84TJSPIJDAzz6TwE9
         TkcWvTA6MzxzmyM9rc8KO7NgbLsqjDE98KrtPDZyhzwU7SO8XD+ZPMc0NDrv7/M7
         e9zRO9wMDrsrs8A7VWbdu9p3ozvDaPw8BXWGu6d6nbsW7EU8CvJrPDnBHjzeVUK8
         P5xUPBPU7TrU3fc6tqP9OzZM3TsTlDE8CgJjPAuZWzzdgj25zMwKPbS5gjyQPSy8
         KB/iPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgMRCWPMzAl7t/azG8df4MvMArILyiwBk8
         7AyqOVMikTuzXG48VjcwvO+fP7w3Cjm82pwNvBaPxrspTDi75n0gvClnRrxzveg7
         9MW7PM3jFzzZqka6i6o5PAl/ErwODa+7Kv9FvOltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwcJq88JxCLO7IdWDissVU8hJHHO3rsIjwpH148fmDgOjYmNrtm2bc6
         1fH5u472p7t9IAI9w10qvLNgbLtBpG87GT27PMH0qTtUOS4856WvOw1+0DtPMZI7
         Bucguy7WILtqbi85lxpKu8vZEzuSk5e76pl5O1N5kTrnl9U7OVAVu+aRIrs6Fhk9
         jxnZO27OUrvDot87R1MQuyeFFbzxB7y7V9LuuPj6vjujrm48XkhivAxFkLyQPSy8
         otOaOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgcDZQPKZTNTsHEWO8FsgKO/+XDjy6RQO9
         8BGFun5Y9bvr2I886v20u2I6Hj04e966KjJtOu77srq8mR09/h6BOwrCo7t5GwS8
         Z0iJu8v0xLtHPu676q0EO/jvEjtL0lC5FIqEu7gGt7nb+r+7d8LGPPzqZbuVyQe7
         8IiGu5KA3zzf4gg8ZrSOO7BhJjzJ8SW7rml6vGb1pzwk/+e7rrOKuvgYQLo2oPc6
         rzJLvB+Fr7tp9z+8D4vWurNgbLuK8/A7o9IfucG/dLlxuDy8p+wnvBjqbDxdtuu7
         sP5uu7dfLrs244c6B70ivI7Rmju19Wq8QBz0u6d6nbsSecw7pTululKZ5bpQotm7
         MGEMvSBxsTw25qE7fZE6PCkeMrru04Y8tUvoug0vlDuUu2o8nClZvBFMY7zzgvi7
         MMqgvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCEJyukzZJ7ziKD889dbxPO/8kjzofgi9
         aYknvFCY3zv/9vi78j8/PJeVP7s8/ay6+hKePCJzPbxsxpm8OOhpvDZ0e7yjUoq8
         mtxkvKR5iLxW4JY95ICevKvyfrkGmcY6c2IXPZGK/Dvb+r+7EqZuu1ULkDyVyQe7
         /zs0PIA/xjulU808X6+ePN9nlTwAb1O8jL3lO7gu+7vAyuI73U9UPF151TwG6648
         kF2fvIMV4Lumq4y7GzXfO7NgbLtTA308ne6kPDBSYDz7uc27dUTLu7/j6TvYRUU8
         auWaPKBMqDxhBNM89PrhvOorgLzyio88S1O2PMJcjjzbhOE8CqvLPFptmzxlaXG8
         oNGXOUGuADtJ9qI7pP9tPBbkMDtu9q06dOOXulA/I7xDqoA8PsXuOz8QdjyBPcg6
         51umPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/mKiPKGUlbuPwUe8df4MvMArILyiwBk8
         fQfbOt9Mpjup44k8dgUxvFESRbz6Nke8IKqBvH5zjbq3+qc8Ipzcu/Zy5LtZSys7
         ErzQOuaHfztTzuu7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxjX5G8MYePvKH1pTyJSau6jZvEO3h+KTxfZSk8T6GdOyS/ITwMBJM8
         w9CZvHuunjyCXbi74RwgvLNgbLtrDFI8mkoKPFZSuDu+Tp+7aYLsuhI4mTxdPxg8
         CAj6O0FkUDz3J7U8ovrcvD6MnzxJS5O7FYkOvKd6nbs38Ms8GlsTPM+SCDyW8Hi7
         eYuQOwETiDxflR+7IXKkuw/8D7xQuNa7A26FOzoDCbxbp4Y8hGjqPKBW0jzdhsi7
         1wtmPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCFJoPCiQx7ueiru79dbxPOXMIT0c/we9
         llP6O99MpjuEEmo8YmGDPFKQ/btEYwg8w8m/PBcGZbzkWJS8eHRVvCe6qj36v6w7
         0SdrvCQWoLzmU0q8mw/Yu7jWqrsGmcY6q3SkPLgGt7nb+r+7EqZuu/zqZbuVyQe7
         ykf/uutIlDxa/sw8AT5lPKH1pTx8pMc7aKagusnAmDz+wYE7xQbEO8KPyTtKQWY8
         ylp0vN/5ZrzN4f87X85Ru7NgbLvMEx08NIeUPFzOrzvx3Kg6H7MNvJ0m6zz7Erm6
         KmIiO074XDsQUBM8nJhHvBOBO7yT8SY82g6lu6d6nbtcdic8085iPDSOYTordJC6
         JFGVO5c8nDzeNl+8HfSEvA/8D7zjio+8yV1APE1y3rx9YhE9cMGAu/JnojvBXYc7
         yrT7PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgEOcDu9DyGLxvrD488rgpPeXMIT3UQ9C7
         1EyKupDCpzvufQa8MmVjPCdeQjyZg3U8tE2sPL6wTrxE9ZK8DzgmvDl6Lz0bkqw8
         xZhYvAh0krxkJUu6DQiWvO7aJrwODa+7nEMhPeltj7sj0pg8EqZuu1ULkDx212g9
         O97VPMQdPTwGE5A8+zaePKH1pTzSEfC6mHUkOgApaLsp4Fc8vFmaPF151TxxKis9
         APPpvAkMnbw1nDI9wzwJPBuVrzyBUwE9NzvyPEuXjDx07dK7/Vztu9Nm/DvOCUE8
         rRaZPLDVqzx3C/g8cKjwvP9QlLxSE8o8JniWPCUIVDwxTQA9eWKyPJBJmzyRFwm8
         os6gOw9hC7zQEvc7lr9dPMpFNT3zovE7xwNTPLq427x+NxE9qHBSO/EVZjwriLi7
         oWwJPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCBB0uhnuCrxYkCA8fQnBPGgvFT0GFuu8
         7E7suwWYkjv+usq7JPI+PBoKMzstYVY6O2WYPLChWLw4paS8Xu1mvDjmM7x66IG7
         nPoMu57adLsFtUc9LMBAvKvyfrnp/6E7kN6dPMMgojzaX405EqZuu/zqZbuVyQe7
         8IiGu3lbrTzhzlQ89FygPKH1pTzGGJS6QP+turRLCDtIID88YtCSPNSanjwLRws9
         elzvvDC6ebz65gc9EMJGPLNgbLuufts8UKOXPIYfhjwPF3G7BNoavD1pFzy9WAo8
         2aKRPOpOjjzUofQ8NJXavDX7rLx7myM9I8e2PM+zcTxs8vM8xKTMPLs9iDx6rva7
         DEzEupQ/4Lqytvg7oZ5ZPK7a1zyf4yc8DWBWPIeGwLzHExY97qPkO2/QmzzXWbc7
         UB/ePA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgAdJAvJtbQLwP8bg8u1crPOVyxTyFWge9
         +InGOxVv5Ttw5bu8TRgQPZzOSDuujAo9O0HBPCSkCT2qlpy8RCBpvFHjfLz6X4S8
         ga9TvCm4nLxgtMQ8+uB+vO7aJrwODa+7ZhcUPeltj7vb+r+7EqZuu/zqZbuVyQe7
         vXMFPYfn6DyXj8w8eZHIPPCVA7xQZVs8QDoTPFmW1bzrK+s8JuCAPGKWxDovbDY8
         DM0OvJiozzvZiv88vWA3PLNgbLtdPlg8U5mhPMb8lTz3w7k8JVsdPM/QvLwtSfY7
         rACNO1r4BryWroy7wJmTOx5oDTp2gMQ8kZOXO/u5Obv+t367b5mWO/EmwjvDEAY9
         KjjkO5Db+rvcI0o8UpQsuuLpBLwcgBi8iFUZPAF5HzxzNf68pL1xPFsy8Dsko1M8
         gpobPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgH2XlujS6g7tOGb07I4/hO/QNQTzTqMy8
         U5bgu5uV8Lh92SK7PrU/O/6KXzxiy/U8SOMuPBvX0DsvUwe8piwavB9B87sKtYY7
         2O8Vu79ZHrwNekA8haNivPjvEjsGmcY64qCxPFXeGrsj0pg8EqZuu/zqZbuVyQe7
         /dSgPIikpTzis7C6GIwePCtGBTxQ/SK86Wahuo264LpSfCE5HVYLPLvecLqDLiO7
         ZEp+uko8TDzeXkk71UNbPAQJEjyml5K4awtWPOyJBDxbGT284BfxOQiwkbtpFMQ7
         yiREPGIQ7bvEKfy7dijgO6bAXDyieC48k/zNPKP6YbrxjP+7FV6Yu1PARjxDwSO8
         v3k7OoO55LofJjQ8ExWEPJhtlTxoOlQ89rhHvNgUJzsEuha8XVOMu2NPpzuhS248
         TVIgOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgBaxEu26e4bsj/SE8WNIXPOqDczzhQOu7
         rGIwO38o5Logeoi7l2WDPeBwWzzdI9c8F+P1PEqYOLyjDJ28O29PvHMyU7z0I808
         /na4OuGZQ7zjQtI8EGZGvHi9wroqplM74qCxPGdDYTwj0pg8EqZuu/zqZbuVyQe7
         8IiGuw1UozzXO567Cl34PB7ahDybuDk6vsWCu1FrYTr1sGU920n7PDMfgDx5AJc8
         pAcnu9uGtDvebzQ6XJaXuLNgbLs7LVs8/rKwuwfZ8jzC1R27Fqnquwn9sjv1rOY8
         2hqjPP4XDTz/xCM81YiIu03sTDrno4s8EoTaO6P6YbrDLeo76j0fPMvCpjw5iXa8
         kr6vuxL+rDsapAW8InOtO4qgsbrG0qy8dcw7PLOaF7sC+Hs7B6mAPbtiFD2Qtt65
         JaDkOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg1GebPFA0hrtr6kO8df4MvMArILyiwBk8
         DHXRuwaSpTsidic8th0zvLLIS7zsfT28mnN8vNQMxrunKZe74rKUO2S8NjxWJ926
         +tetOw9dzzvoDM27yDNhPLaST7zEySu89NI4vLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxjsvA6DTI9vIzOBzs8rxS8U/c2u+qcNDykRE687sZkvPzaP7wxJ2C8
         7mVqPKPXK7y7dAC8/tsVvLNgbLtlimy8JxVtO3grWrxKWFe8O5QivHqMWDz0ho28
         kpOZvNuQarwOK4O8KzaHPE3yubsoY0e74vFCvKd6nbv4Aoe8j1ZpvBdHjbw3pk28
         umHVvImtTTxolSa8SVEJvCeFFbwv8wo840T6u69nvzuwaR08Q8WBvG8IzLyQPSy8
         8ALNvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7VSSPHNYkrsU4C28df4MvMArILyiwBk8
         nPgZvIdQqjvo4Ls7879nO/I4ErzyQoQ7PZUyO2kXQj36ep67ms8xvLpIV7zsb3i8
         Iw5IvE78gbyLRcy7vaN1O4GO07vhOee7mIPPOiUacTvb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxG4sE8Ac7WO0kehjubN1S8PjBiO60gfjvPZNS7Ld4vvPzaP7wxJ2C8
         7mVqPOb0XTxYEJQ8NH4vvLNgbLtlimy8pLOVO51g+rtU9HS8BhCPu3vnHjxbLmi8
         mBmCvFJ0fLx8gpS8WHGkPGPynzvdsfg7kFtNvKd6nbtqs6W8Hqeou0trT7xo2mW8
         tiKOvA77EDzjxve74+D6u4SpK7x6JcM73JFkvE4m2zskdqS5zcPzu2vkR7yq6Ca8
         apSkOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgTDOaPBkdjruTpT28df4MvMArILyiwBk8
         8eS4uzdJojupDig8iaczvALfXbyb1kC8/R6dvNn3UjvGKXM8WgcdugZlT7xQb5y7
         ZGyLupCOIzxGuoK7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryvgBi8azmavFNVyDv/nvy76Za3Owl3MTzumCi8LXhzvPzaP7wxJ2C8
         7mVqPEncwDwkrSy8NH4vvLNgbLtlimy8UDnJu0bXcLwM+mi83BA+u6poIzyaMW68
         R0yMvFJ0fLx8gpS8WHGkPCrPITwDUWm68WFKvKd6nbtqs6W8mxanu2nlZbzHpFG8
         A+gKvDtGFDwVruK7PUXCuw/8D7y+buw7tFUHvN6isDtuaM07MM81vP8qjLzEkyG8
         CkFrvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgglybPE4JhbuidUS8df4MvMArILyiwBk8
         urrPu2gAnzs6myk8LZM1vHf3TbyZ3j68X1GbvAuSbrpShlM8/U9Wu4Ethrt/UfW7
         UUXEO/xQFDw4o4K7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grzr4Za8kZikvCtGBTzm2/W7iYe4OznJQDyiLoW8WMrCvPzaP7wxJ2C8
         7mVqPMl5m7uvnAa7NH4vvLNgbLtlimy8W6AFvaYH0bwf8Du8P1+fOziSRzwQcJe8
         1CawvFJ0fLx8gpS8WHGkPLcPBjzZoAW8uSZIvKd6nbtqs6W8OLOdvHiArrz/+h28
         xMWXOwOnLDxE3Ei8JiuQvGwgJrxzE7S8GbkzvFbkszstIye6WVQjvLv0OLwsQAy8
         7/u0uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgEVHBOyysHLz+aqY7df4MvMArILyiwBk8
         K6eFvHfd3jvOUq+71rY8vGrUVbwe+kS8MdmdvAXhJjyISzc8YYwEvN/DGLyjcgW8
         C39BvKtACjxSAM06rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grxtn1M67V+YvLeYaDw+PYi8SkPQO0Qd4rtc3Cy8xtaEvPzaP7wxJ2C8
         7mVqPEDiHz2eDYq84RwgvLNgbLtlimy8M2iMPGcuTbxr9VW8NQTXO1+SHDzOIIC8
         7rKzvFJ0fLx8gpS8WHGkPMn/tzyh5iy8+BlOvKd6nbtqs6W8uhKPvKFqrbx7PXS8
         /Ki6O0zCkTovNgK8gxIrvGwgJrytto88MweAvBXN3DstC5a7c/eNu6QQNLzEkyG8
         BFoTOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgeNuAPLIJiLu7ThW8df4MvMArILyiwBk8
         zfO1u43OgTvrVgs8S74jvK1fILz0uQo7NNJAvPTTVTzJNzM742DSu8EHKrxqrTS8
         JHEDvPT8n7sr1TU8aXsMPO7aJrxL0lC5yOvtu7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         8IiGuxS8Grw1FoU83acWvLeYaDwm7SC8npWpO8I5XztXIk68bxldvPzaP7wxJ2C8
         7mVqPJMIqjwoU2C7/tsVvLNgbLtlimy82ttYO/vFL7wcSiy8kurCO6QQWjwQr6G8
         UznHvFJ0fLx8gpS8WHGkPL1E2DuMBsS7wN5LvKd6nbtqs6W8V/7svDeHyLx4UBO8
         IVCcOxXrNDwoxWi8fJCnvFWXILxr7My8SR0KvFFVrTu90LQ7JBNNvDlKgrzEkyG8
         iGoOvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfWmNvChpB7w4ZsE8df4MvMArILyiwBk8
         l9levC0EdTuAKB+8II1KOq9yx7t9Oy06Y1guOmtYbj2qMnK8WEs6vLK/c7z5qoK8
         H1RovKkzhryWnBG8bwQhu3i9wrrp/6E7AAM4PLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8Grxam8k8/HC3Ox7ahDzd8lO8V8K8OwzXYreaoSW8/zSEvPzaP7wxJ2C8
         7mVqPKyP2Dx2/A28b/wavLNgbLtlimy89eEsOpfvbrznS1e89/7XO4GWGzxMXoG8
         ISe0vFJ0fLx8gpS8WHGkPG9muDy0eju8+BlOvKd6nbtqs6W8A0CJvNv4rLz3VU+8
         Ru2fO4m5cjvo5Qq8NERYvD4OG7zCwxo7hrRUvN6B2DuF22g6iCgMvGCGiLyq6Ca8
         wBL1uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgPekUvONwO7yCdqM8df4MvMArILyiwBk8
         ZXKGvLIG2TsXHPu7g1BAvLEoRLzkgQy8fZKzvINywjtJPwY8YR6Iuy8ztrvS7/G7
         SiVIu8+BQTx2uoa7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzYjT+8ix2+vB7ahDyfGHm8ZOLIO49Dhbuwowm8AVh8vPzaP7wxJ2C8
         7mVqPDjk9TxMZyK84RwgvLNgbLtlimy8B6b4OhyBPLwIm1O8YRfUO6ZdHTz4GIG8
         WXqzvFJ0fLx8gpS8WHGkPCeRtjy/cjK8+BlOvKd6nbtqs6W84S+IvEC9qrw37oK8
         J5y1OwsrCrvldwS81icjvFWXILyu55c8TpxPvGoS1DtFsYU6kQ38uwlVdbzEkyG8
         dcI5vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQjdkPB2Ly7veQrC7df4MvMArILyiwBk8
         /lhbvNhRxTt/kTK6wrxkOwu6AbwMTmQ7zlzEOv4KTj2Btji8ByNkvPPkbrxuJne8
         LLlYvBHOfLzZzTK7px2GOwl/ErzhOee7fyNRO0452jrb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grw9rcM8IcfeOyURxzzJs1a8fBTVO28PNTuBqxK8H46JvPzaP7wxJ2C8
         7mVqPHlAvDxmHDm8NH4vvLNgbLtlimy8qrEQOyr8XLzDKVK8Cw3YO9inKTw7/n28
         t4O3vFJ0fLx8gpS8WHGkPFJPqDxgbEa8YNhOvKd6nbtqs6W858KpvD0QtLxIw1W8
         gCi4O+QZqTs4FQy8bSSDvGwgJrybPcK7shtivJay3TtWwyA6wY0QvK04jbyQPSy8
         10qnOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgiNyDu5V807uH5Sg8df4MvMArILyiwBk8
         MRyAu1KBWzh3k767tDQwvN4gV7wFjEa8LMiqvDNKPTsimjw8AHNju2odfrtdCwU7
         7FLLu1AANruwrf+6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxHooe8nDCyvOd+DL2tBwO81xucOvIt2LuU2dW780M8vPzaP7wxJ2C8
         7mVqPIv0NDqPrSA9N2wYvLNgbLtlimy8P7NZvMUiKLz6wA+85Zj+OdT567t9uvS7
         AAxovCloQLwATze8VGUwPAJFEzyM/AA9XHtHvKd6nbul2Te8x9g4vEw0Y7wO6c67
         9uYjurdKF7vWyoW8EhXTvISpK7yVj8+8mYdTvEO4WDuF5gy8jgZpOJ2u6zosQAy8
         rchjPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgpvNNuxleTrvkBMY7u1crPO/8kjyBvAa9
         b/tQujOVTLvNS/y6QLiPPWvQkDzG5pU8EBwFPWcrgj3j3Ii8LFJqvBXMfrzpy468
         smhzvMXqpbx1DAC8EGZGvE7OMrsqplM7kN6dPNKf0zzb+r+7EqZuu/zqZbuVyQe7
         YaFcOcl9sDxiscs8/CgGPed+DL2gXxQ8p795u8yeBbvQCqw80kq8OzYmNrssJXA6
         R8Twu3YrCT2wT3a85AoJvLNgbLvOY0k7qNZHPJcKEzykhTE8RzkJvGariLtpE9m7
         fW0tvIbVNryYjRy8WpMaPFolEjxp5iy8dH1JvKd6nbtFDxu8tY1hu4Ai1LuXaOk7
         UouDuxHAajr3Dfg8HXQIPNl40rukyWU8sQC2O4Dg3rsM2bO7hWDYOyqexDvePhy8
         HYuNPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgY95Uu5NovLv2uBE8df4MvMArILyiwBk8
         COK7u0xVNzmMP5K7237puSR0/ruhNwG7oZaFOzdF6Lu1VDW8IX3Uu+WnNrw0y4M9
         I6QWvG0ueryafFW8eXu6ukpG/LsGmcY64EvsO5GK/DvXptE7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxIdRs8llv2O0Srtbw0lf67BmRqOku9wbu3vju8vJw1vPzaP7wxJ2C8
         7mVqPAEqejy3Pa48/tsVvLNgbLtlimy8zSamOyPNArwkHcO7A3mdOXT2DbyME9q7
         ZY40vB90B7yQr/m7X3q2O7hCPDwNE7g8bMM6vKd6nbvJ9N27ZtMSvEEBJbymhD28
         WxjfOk/8a7s0oem71e21ug/8D7ylJRk8gg31u30L/jlvbuO7ei8kvKuJObz3McO7
         PV5LvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgel8cPJvZmbuGBFO7df4MvMArILyiwBk8
         OmHVuxgmZzv1Y3A7PXoeuyaCC7ydrIQ8ssw1uzXqzrugwQ280gI3OkxJYT1OWBe8
         2DA/vGt0RLz2U/O7sizcOrjWqruYzfq64EvsO7S1CbzaX405EqZuu/zqZbuVyQe7
         dfsJvBS8Grzp6M870uRVOvCVA7yPcRe82e47O8NrkDsdhwC8Wn0MvPzaP7wxJ2C8
         7mVqPI1CObwEQCC8jbsQvLNgbLtlimy8MY2PO7Kj/7vG0hC84qhHu7P18Tpa5gu8
         DX1qvA+EMbwmuCW8Jr0VPOfGQ7yII0e8c3s+vKd6nbucfSC8re4nvGCvS7wIJu+7
         dh2wuxOLfztxTEQ7FFgYO1WXILyG5TU88S8/vEY+nTuSti+7HHOZu3LA+LssQAy8
         GxKxOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgnxGdPDi2j7vAukG8df4MvMArILyiwBk8
         I7/fu0O1sjvbBiE8TW42vHBqSLyhhDO8/R6dvNRi37qbCwU8FA59uxk+rbvEI0A7
         yReKu8iqOzwR5Wm7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grx8p6u8T0alvLIdWDhNYQ+8GSSDO4M0LTxO+Um8mMCKvKTxkbsTYG+4
         tsH5uwOu/7sjwXk84RwgvLNgbLtTUcM7Tr4SvGyihrxKlVq8wYC7u2SpTDwKV4+8
         NLivvBAWPrxLuz+8tdwFPPtISLwNqSA8o/48vKd6nbtxtB68ri+OvBKVoLxPzVe8
         Kbt5vMlJIjwJJxG8U9oJvCeFFbz5k008q+sCvNZ4wjuL1Ro8yQCCvG9UzLyQPSy8
         7GLsvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAghh2bPAfbhrs8EkO8df4MvMArILyiwBk8
         zgG4u5m3mzvT3is8H8ovvN5VZryG5UW8n72JvCQ2vbumiws8yYHcO8d97bvUR7W7
         ATpxu4O7yjzcIZu7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzjG6G8UviJvIzOBzv7yPa7PQWpO59YHjy/cGS8vOugvPzaP7wxJ2C8
         7mVqPGRcWrvJ7+S64RwgvLNgbLtlimy85tK9vAFonLxxVym8i7/DO52Kajy4Pai8
         LpTSvFJ0fLx8gpS8WHGkPGN3BrsfUMi78WFKvKd6nbtqs6W88X0JvdSZ1bygJxy8
         Fq6LOwf2FDy4IEK8+Ad7vA/8D7wh0uC76yXtu8/ivjv+Gx88f6yCvAxmxLyQPSy8
         LU/rvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgamydPO3ng7ulmki8df4MvMArILyiwBk8
         Oc6/u0stnTvzui48Me40vKswWrxdyUO8XfCkvJIFW7sbiDA8nK1hu6XIxrv4sJw7
         ykjzusriZjwJoO27rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grx8K7G84fKfvFNVyDvkVN+7WzuyOxDjSDwmM4W86zzGvPzaP7wxJ2C8
         7mVqPNqyrbtimpE6NH4vvLNgbLtlimy8GXwCvVv20bydpiO8kESpOxiRYDysa5a8
         Nm2+vJ9VcbyqmYq8fOCQPCRm7bvGaaC7kFtNvKd6nbvX25O8HjLqvMGQvrwpewS8
         4mOgO0yaWzxbToe8CHnNvISpK7zCDQS9ziq0u64/Hzvrsas745kCvCi287vePhy8
         bRkUOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgcgJHOwUb4LsYVZg7l3mTO+VyxTwDye68
         6IJ9PPKDBrtswzU7AHm/u/OoebuSUvG7g5SlOwvvM7xZkyS8LXOAugTNrrqoyVI9
         9gYrvNFNP7yF4yi8hdUGPO7aJrwODa+7W5PTu7gGt7naX405EqZuu/zqZbuVyQe7
         dfsJvPD3Oj1IFKc8iTXsO4lU57x720Q8eSYLOyx/jzthXci533n3O8XCYTy/9aI8
         7LSzvIgqxTsf9TY9c3LAO7NgbLvZ7M88IUYUPA9TDzyvZ8g57KkOPKyht7ujtZE8
         v4NzPHLOlTw4JwA9M8ESvWDiOj0jzPM8eM1Cu6d6nbvV9xw9qHvgPEngjzyDawM8
         CJzZO9bnVTykRb87rLu1PPpzAz3LAXE8cjsrOmq5BjwVqTy8GPwmPISGLzyq6Ca8
         J9PSPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgdNhMO7Ioz7uW1oM7DxiLuf+XDjxd4wi9
         iZVyPIIfS7tkZno7jq+JO3xhO7v+zpu7DaAHPNRuU7xlqH28P/wmvJMcRLzoo068
         nuodvH8Ytj1RDxs7TiESPO7aJrxbsw+89NI4vKhEHzzb+r+7EqZuu/zqZbuVyQe7
         8IiGu4S7Gj1N5sk8ledOPLBhJjxK8J47AIdCuy+/Dzuihho8XhslPBmCmDyZ7qo8
         0pCqvFBPbruYahG6/FRIO7NgbLuVznY8xdSAPI9HJTxtd6K7aFSTuiu1AjtzsOY6
         /hy+OxjhTTzy9Y08kRO4vMYWCz3z3DE5t2liu6d6nbtj75w8kveQPHaPDTwsWYS7
         DNzlu1VYjjva5647/JESOyeFFbxNgyA7D2kTO4WeAjyCJQS8fW1MPGhEkTzaUC48
         P184PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgMawZvMQDajxMlui7Ht0+PO/8kjyXTwe9
         AREsvGWpKrxppEw7YuSOPF66FDw3mxi7rfqSPMT8crz4HJu8lVNZvMVceLwoAoW8
         ovz9uxPMBj4dREO8m6rnuljjHjxL0lC5h3oevIIf5Dzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu/qOoTzGdcs8hoaqPLBhJjy7y5q7e17wuwzkJzuIHBw8NMkHPGW2Xjy/9aI8
         7JHMvL1CSLzFYB27XxsROrNgbLsFNJ88i0SLPEPfITyl6+u7D7Bpu3UO1TrEST46
         GMyGO1gl/jt34k08Fd54vFaF7DwNmGW7mOXRu6d6nbtRKU88C45tPH4X+Tue0Uu8
         5OI/vPsLoDuzrkI6tguTuyeFFbw1eR28Q5wJu0cdxTsNKwm8V70ePP3tgjy6//E7
         N3ZYPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAga5vCO+w5FbydgJU7df4MvMArILyiwBk8
         0ULpPCZfujtscYI7YmEyvCEUPrwYrzW8R8RcvO66vLte1HM7feAfPPoS+7qmoec7
         gCrkOtVrODvO1AW8rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grwjr5S8DV0VvCURxzyvgYA84Xk6O/7p/jmCs5k810/rO2X7pDvWK348
         rqa/vE38XrypGOU8jbsQvLNgbLuLJuE8KMIHPNriGzw9sVs76Eudur+7CboFZ686
         aJzDu2vHP7tLIFQ7PKy6u436vbs3DgQ8xRE0vKd6nbs/zOk75Cb1Ox8XhbtIwiG7
         tTYHuz06qrqIcAM7OIzPuyeFFbxI2qI7xFDUPN4Oxju25fM69xS5O8ngKbssQAy8
         Dq2ZvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgaCigOuSWJ7wbqiA8df4MvMArILyiwBk8
         sgpGPU4hwzuPeAm8wmg1vG+HILxGLCq8TE1uvKmYtLopiNs7nWWQOrxbBLy8y7K6
         xBMmPOM7kztk2YO7b1A/PIGO07tbsw+8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GrwZ/6C8pEfMvOd+DL304Ew9rXjtO9moDrwXtYa8I6WWvPzaP7wxJ2C8
         7mVqPAIJirsN6rK6is0nvLNgbLtlimy8+u39vPHu9LywLSk99JTdO8cjyrv677+6
         Wwlnu4YOTTvsyb47jDvou9N+Q7y/5o68rozXu6hGFjsYfyc7H6tWvJafVby3UCs9
         0VrTO38gnrt35Ye8swSTvD4OG7xIvgS9f2RIPQRC6Tv87Rm8BR0GvCosO7zEkyG8
         +2lzvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqnkEPF4LM7zCVpg7u1crPOo3rDx1EwW9
         5+8+u9R1XTy/7D+7zw5LPbbsmjriwho94dbxPOJbOz0aSUi8rMpUvP1ZebzZ4YS8
         98BmvONjnrwEUtM7np+svIpfZDuqEd88oLvfPBOhkTzaX405EqZuu/zqZbuVyQe7
         YaFcOaiyzDwWIcQ8mfzzPFNVyDsyEB88sadOPBkIALyCJNU8BZKUPMH0Kbs2oPc6
         FlDxu4fzBjyrBXa7XJaXuLNgbLtsJH07UhaiPKX6nTxib3g8GnCCPFHIJLzrgTs8
         N7ZjPJx6yDoVoc454+e6OgmVUrycjEk8yz7/OqaZpTshrvK6jRSmO6imbzwk74A8
         0RRZPMLbkLzh+p48Ef5xPBbkMDs9bok8eb5QPMKQGjw+FQW8/EcPPVCKrTxlSuK6
         V8hTPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgHT7dujSyHryEM0A8u1crPOVyxTze/Ai9
         xO8iO1mN0zs2CyS8NxAGPUqdhTy9Ja08dKyBPHL/QLwFTJW8VuBkvJtfarwP3G68
         DyxHvGbuk7wanJA9Qiy2uwl/Erxbsw+88n3zPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu4fn6Dztvs48omiZPB7ahDws1Vu71q8kPN5BabzBoL08kP53PK8VNzwG6648
         UTgBvXQfObxjaqK86tF6u7NgbLvOdOU8c3PuPJtHhDyfUlw7lxTNOwnJBzszA6A8
         OWNqPBGmojwI2908quH8vAyMIbzaQVU7qiIMu6d6nbtdevE87NKIPIwhhDzmO4o7
         Ns8jOxulNTrKavw7bTwqPM9Xhbpxy4o83EysO/9uojvQ6e67EAe+PI+qCDzEkyG8
         kTjZOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgKSwWukjPE7zR8SQ8df4MvMArILyiwBk8
         FQGSO+/mVDvsLeC7LgUqvH6STLyC3za8jpVuvCUED7wLDlW68A3XO0FOqDskuU48
         OF2HuqFX7jswmTa8rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxdWEa7suNsvCURxzzm+tE7E30huwjgczvyHK67im0HvPzaP7wxJ2C8
         7mVqPHLihrxevwA9y/Hju7NgbLtlimy8OoGVPIF51buFlB48vUZ4vN02nDz1skw8
         aJyRPClDCT2ujHI8BQnNOnYKWbwAAew8oFYlPCUIVDyrXns7LYUkPIOGjTwnXSs8
         8A6QvBXbzjy7shs8JPlxPGRe6DtgT2I8T9xrOyllgjsbkAO80ml0vLApmLyQPSy8
         DTJKuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgedpBPa+zDLxgRwG9l3mTO/+XDjwEmtu8
         9jxQPITEGz0iAEs9N2ZJO1qTdjuYtbs6DF+FPETYCrxtUGq7W+SFPbSBNjxj9C+8
         iUUPvFAskrzsNxq85ICevAaZyTzW5KY8ytYqPNKLujvb+r+7EqZuu+ub5juVyQe7
         /dSgPHbMqDx2dKk8kiCYPPCVA7wdAZQ8Gt35PKuY7zxfAck8477GPHZSrDwfwN48
         hUXxvOAJLbz5Noy8joi6PAQJEjx1dsQ8zaNrPGlFwTzYpMk8l8y4POtqIjyj8Gk7
         E5nNO5K7gbs8IkW7z61gOchEB7xIbkS8vOFgOlN5kTplZSS7giI3vC/nTDudeSE9
         2xk8PHxqETu/BW47rfxeuMO6hDuGJru7hQvhuwZF3jwrC6A82qFtO9Wynjz0+yg8
         jx2zuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVbbZu06QMrtV8Aw8uP6ZPPQNQTybf9u7
         iezRPNfoxLwCd1o7aDgtPaYslD0+D4w9HQEGPYTJbrznhzy8BcZTPLjY4jv1Rnu6
         0hLAPDOAmDxblT+8iBrlvOpScDyh2Zg8c/PRO7hNXT1+0TA92KxVPeub5juVyQe7
         ujn5PNPx7zs4YLa6ypP3PLeYaDx/8fY8mgRXu90pY7xiFh89vojXPACpwTyWT1Y8
         EDpjvM3Sibvt0BW8msVvPLNgbLuPazM8mMIjPHNCzDxsj1Y8Yz4rvPmMGjwZpS89
         0/G/PK76mDyjPoo8KKZ6vECIlLxw85I8s33dO6d6nbtjq3s8Wnq5PE3exDzZlB08
         ytoDPDeCMrya5gk99BVCPNl40ruMZZc8Uh2cPHF/mbxh2qI8g5RDPW7ICD1mysE8
         NtS8Og==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgAB6jOlYNFry7uw08klHePOqDczx4IZu8
         aykUPMuVezuPmqm7QlT0O3IwN7zCkty7vryhPDZdfbxNypO8QDeEPJMIsDySfW67
         jt0iPSrw0bsdNDu8E93IvC8PqzyqEd88bVtSPAjOTD3b+r+72KxVPfzqZbuVyQe7
         7T/NuwfsqztyYwY8MEiXPGKDtjxzNbs7urVYu/jtpzuF9iI84V8+O8R/hju2XXs7
         uK49Ogs14rsiM6c8ueqRu7NgbLsTkRo85+4YPIJOjjtbbRg8F64hvK/f+Dv6Oxg9
         avK7PCdwtzyhkrE88SUCvGRjxbubSMs8vOFgOlN5kTqw9p08GvxLPKztwjxNmMM7
         nkhXvPrOVjypcXk942wHPb5lFTz/Zo07YgeVO7dvjTv9WwO8iUOAvEdcqbyQPSy8
         lzsjvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqqKYPDnLhbsqXz+8df4MvMArILyiwBk8
         m8zyu2l9qDvV/RQ8fo8wvO+aQrwmPD68OsKcvCHdZbsqpTY8NkMMu2Hgp7vFBvq6
         tCmhO9QjRjwgl7q7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwGGLi8pPOVvHOxJLyuBA28YM68O5w2/TuaEgy89vBwvKBGG7xjYCC8
         3eDkO2WPG7y9QAE9w10qvLNgbLs0iQa8lh8+vJdhQLz0JYQ6cPsmPHN4fbxeSfu7
         p3tavIbVNrxOwDa8JM/ZOwRtKLqA2Ag9/lpRvKd6nbtQA+S7XLIsvFH3ULxbEyo8
         uX0xPGJMy7z0jQU8tZDmumwgJrxchZE7mIc6vL3duzuuU4Y4JUM8vPeehbyq6Ca8
         l2caOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgMNCZPBqcf7sZk0S8df4MvMArILyiwBk8
         l26/uxn5ljvgDy08AoEyvIoyXLxi5Ty8MfKevGKr/rvOZbg7LxKYukG8QruSico7
         jDcGPLKKQzxx+QS8rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzQ3Si8K+uhvI8NAbuOige8tbmpO9jECTyjITK8/uCJvPzaP7wxJ2C8
         7mVqPAuDcTxk7T27w10qvLNgbLtlimy8QxQovC0EgrxH+AG8KWbpO1ZX3TvBRja8
         wmmXvE0sSrxWgVi8LnEsPIdaIzphsac8kFtNvKd6nbs36EW8rH2tvJlNlryVZg28
         sR2lO6C8TDyKXWe8j2KVvISpK7zBNou81noIvByLtTtKXvY7G/BIvNW8n7yq6Ca8
         toyfvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfLGcO3t50buGTS87u1crPOo3rDxATgK9
         1VoLvPJdcTvFduS68F4hPCpizLtuHnE7wBcTPOWtJjwY24q8DEs2vGBwvbtlfQu8
         D49VvE43W7zvcPo8sWJ7u/AegrsGmcY6bVtSPFXeGrvb+r+7EqZuu/zqZbuVyQe7
         YaFcOaiyzDzT9Zg81WNFPDZ9Rzy5zVW8O/o0O13EULvuYqm6EcmMO+dzKzujgR48
         kmppvMdtlLiodAC8cbetPLNgbLtdU8E8AQRIPNJppzv4t4O89N0Ru3RWl7rMwVq7
         ZFvPOzsUiztNfCc8ciQvvDosXLr+/Mu73cglPPu5ObtKinw810qQOyCHDzxPIHG8
         PjCvu6/RojvRv+G73dcdO3QIRzsFh6S7LNZ1vEVsCDziVDW8mx09uh50LTsnUh48
         THFjPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgWz0tvGP28bs5poo8df4MvMArILyiwBk8
         96E/vCccKTsCNPm74CyWOyZ/yLuuRms7380kO6kqdz1sMF28J29YvNDlabyGh2W8
         0mZhvKpHlrxTs0a808PMu4pfZDvW5KY8JlIDPFXeGrvb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzL78o8+wQFPESrtbyKJhm88Vu0Ogz81bvHk0a7VdyPu/zaP7wxJ2C8
         7mVqPLz80Ty3Mq484RwgvLNgbLtlimy8hULCu0MoeLuav4K6/GyfOyBJq7wn//W7
         KCFPvIbVNrwpzCy8RCibO1LxPDtRXBo92KE9vKd6nbublbO7cZJ9vLqOZ7wZyaq5
         nC6CO/gnfbxxfxk8QJwROyeFFby/QuQ7nSXsu90qKDqxlc67K54mvKWRS7z3McO7
         yfCVvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgxuCYPM7chrvDOD+8df4MvMArILyiwBk8
         SBLxu8vroTvTwBQ8rPc5vPIbP7yvLTm8YJquvDo3Prs0yiQ8kzwHO5pfV7ub9fa6
         ZI0EulB3+zueJ4O7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grz7+7689F+xu/bMRbwYJhM7UssIPEqjELwWGSQ7KIejuzYmNrtOels7
         3VVvvJkHSrxWnrW74RwgvLNgbLsla248NTjROscmCbuYbOU7RQg5PPAttbwUXQa8
         9KRSvIbVNrzdYy68A8T7O9zWcLwoL9o7dldAvKd6nbvFPQ+8eCu3uw5aSryY5bY8
         h9ViPBBLPb2D5347B6S/uj4OG7w88Kw7LxkPvGPGxTsQaA88uryCvF8PyryQPSy8
         3wfzvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXX82vL1ZODy6Oxu7df4MvMArILyiwBk8
         WNowvKDSJLzlfRI7NLe6ulupjTyZ9ic8XjXnO4oPhLrt81o9F/tCun5AW7zoCoW8
         be5bvHsdpLyI9UI8mw/Yu+pScDzILAk8LeqCO1XeGrvb+r+7EqZuu/zqZbuVyQe7
         YaFcORS8GrzaY248Zy8cPI8NAbvlMDu8fa8WvLzWxDuc4fS7kqVCu/zaP7wxJ2C8
         7mVqPBUgrruW5n+8Q+66u7NgbLtlimy8OebpOlc9srlVblm8XN4fvIaxVjwtbX68
         nPGCvO5/bLy1BoW8b36OPOx/dbtS0V+8NIg4vKd6nbtMd4i8kHeJvFIbXrya2m28
         mkNuvNyo/jtj9g68B/TsuuLpBLymyko8tmsOvHeqJTtt59U7DXdGvJLigbwsQAy8
         K9uTvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgh1xmPER3jLuM5fa7df4MvMArILyiwBk8
         SP3tu8nxjjtkMt47Gsb+uyyhErwNWMg7MSgqvFIVMLwSWeG71/Lnu0nMkDysxrg7
         nAoVPPUSELqH5AS7i6o5PLaST7zEySu8GiIEvOltj7vaX405EqZuu/zqZbuVyQe7
         dfsJvBS8Grxc8w66xfLzu7IdWDhoSh+8NHytOzY+zTuxp0+8sq6IvPzaP7wxJ2C8
         7mVqPJ9aMrx/owO7w10qvLNgbLtlimy8RkSPu38tebwI+EK85W/KO5aDPjy6pp68
         7QLJvFJ0fLx8gpS8WHGkPK+gFLwikbe7mBNRvKd6nbtqs6W8MgrrvKk0yrxO+FG8
         xsmHO7RjMjpVSOa7PWQLvPhyCrzzgvs5vWsFvPIhwzs2nxg8tP+CvFRNzbyQPSy8
         0zHpvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgeCcfPNU0ArxT4rM4u1crPOXMIT23Ogi9
         WfR+vD205DvcR4K76alJu8P/NLywjzO7yPqhNhnVHD0duTS8nB08vOggY7zTa3u8
         vs1UvLmSQLwAVNc7px2GO+7aJrzhOee74EvsO6hs0bvb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj2WC8k88AhzOytGBTy6sEa8uvhuO2dKpDtQdaq70nCZuydTD7oVlwY8
         s/85vOqevzyUwQy6HJsLvLNgbLvrSls8TpaAPOfAX7mu8Fy8jgLEu9uxOjwCQmq8
         F+FLvF6uLLzOOgm8JtP3O2HyrjsAHyU7ykQcvKd6nbsE8ty7zOZMOsc5G7zEvmu8
         wzdovFMZ+zvj+Qe8PQKuu2av87tUPz26UGdEvLe6yjtmuPY6ovuzu96vKLuq6Ca8
         USS9PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgbodcuxwICTx7G8S7Ht0+PN+t3jydJP28
         CCtQPLVMEL2EWMA8hZJpO1UukT2HYB09W3ZePIEjaLwwtIO8m+gRvBQtdzu8sx89
         pHq+PCUuJLwcDji82LFRvFmFjDy9LNo7yENMOmdDYTzb+r+7EqZuu/zqZbuVyQe7
         +ovnPFAz8Txgh588YXRmPIzOBzsHhQw8D3XcvCLuiTyCBOK5iBHLOyxc9ToVlwY8
         RBkAvLPhVbwe1k08OfTUO7NgbLtfmBA8HcOxu3OKtjvM5AG4xCtEvEZhqDt1PBo8
         p1XYO6MnIToz8WI8ax2AvFbLrjxBGTy7YAEAvKd6nbtPfaU8S+pbPNbhGTyl25Y6
         RkGlO7++Y7vBLak82+ojPGwgJrzBuAk7LBqju40ePb0mbbU8aEdQukumETzyxQ47
         4YnFuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgpu2Gu6f5uLs+JRw8df4MvMArILyiwBk8
         oX7Du3NSSrqFiJG7xDTCO8pN67uSiqQ6hh6fOxcpV7yuSHa862tYvF+laryrUHi8
         7/IhvIwJYbwScog9CnjBu/AegrvILAk8dUiXPOltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxQQcc8oQQXPN9nlTzYWga8AjhiOZSs07uutbu7dU8PvPzaP7wxJ2C8
         7mVqPJsiP7zvEYu7/tsVvLNgbLtlimy8gq6vOprO5bsP2567cSmKuth5YLtfeiC7
         au8GvITdC7xPEcm7eSkEPJlSaLy+jkk8MJwpvKd6nbsT3g68QdGmO/vgybvjw927
         yVrfugbHM7vQAjq8YKV9vFWXILyViSY7G16NO463LzpC0oG7tqMvPIisebksQAy8
         sCyuuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCWwkPGYTCLxq3UY5u1crPOXMIT3Z1Qi9
         XYH4O2bz9jstE8I7x0DIO41xtTzVJ8U8R/o/PEeZfLxUh5O8KmgmvHjkDz0u1zw9
         Onc4vPp0n7z7wE+8/5s3u7aST7xbsw+8hSXZPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj3Jv808F/InPKH1pTzbAzE8Fw53O/is7Tt6kOG6/I/nOgsiOjxYEoM8
         tQ0zvMZSqjzKyhA8clEfO7NgbLtH+p88c0bSO1SEljqVBwE8e0jRO3EvhjsNmSw8
         voBLPOWTuDwF7g890q0kvTJDHT17EUk8Z0CcO6d6nbsblBU98RYBPdfLPDwKegc8
         V97AO0S6djybX4M70/JwPDu7nTx7chs96HShPEdXQTdRnys7N6pqOy5xYDvTQAS8
         OgexOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgAxPqOg9gCLw1MO879UwEPPQNQTwwUA28
         HsQfPIsBPzu8zVa7qxyHPLIWgDydxYQ8+IxDPNaS/rsoZyy8rFfqOUtMaj18hYC8
         OH9cvHuJj7wmpFM7eXu6uu7aJrx0wG27XX4QPKhEHzwj0pg8EqZuu/zqZbuVyQe7
         dfsJvOtIlDyEOH27N6lnPIzOBzs9aM07QeGEO0w3vrsLRig8Fcy3O47fBjtVcy48
         9vaAvIiEdrwj/Ie8w10qvLNgbLvMVYo8tNNzPGOV+jtXi6k55ugTPLX+Yrt83Jg8
         dVB/PER1dzyp+rQ8BQHavCq4lLzltf28Gv/Fu/u5Obuixfw8kHyXPA/ckTwyL6o6
         S5ecO9WLQ7sZhEU8HVImPD4OG7zvz1Q8GOOnuwL9QTxkLIW8hFDNPPA6ljyQPSy8
         2B/EPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgy+IYPXYbHbw4brO8QxToPOo3rDycmpe7
         xY0UO1QLxzxH+9E8BBPZO6UUZLuCSSE8Hb3EPEzgGrzIs166CN1OPDOyCDwFdS07
         Q/jkO8esiroJ5vG7eL5PvQdqQD3i3Fg9ytYqPHGPAj1UeOI9uklEPq9v5jx212g9
         +3w6Pe5tCDyhyzK8Ce50PLeYaDyuyCA8EtG0OxAO4TuE/kY9WvgZPTdfMj3USAk9
         Rx2svHGBIrzw51W8dwolPdkSCz1kn4k8/9HOO+LnBj0OMqg5ASpzvJIRpTyNfQ09
         qn3aPPGh3Tyejbo8FKuIvNUjB7tilBg8Zn6CPKaZpTu2Tpo8Xid+PNGx0zzrQb86
         1majOyDhorlpsWs98xjdPEmcNjy01o48GA1hPG0XgbzfQKM8XurhPPYf6jxYHd88
         Hc8Vuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgJoUyO9y3i7tGJQ87Uy+ZPWJqLj1ZFKQ5
         Mmg6PJG/5ru0WOU7W0gLPXmO3jxP3vU8O94cPeWijLuSlys8P93EO6MtGDzwBL+6
         Mr3IOV0eFbzsTqu7feo0vUWbEj1A+8I84qCxPKjOKz0dRLA907YnPgRqHj3EFe09
         O97VPMvwgDvlp0q8o4DrPN9nlTwQlnI8ARaavASu2jzPgJc8qIrUPAnZMD1M4Lo8
         Yt4zOweatLuWXxo8yAamPHOjcT3Qmx084yOwu0R3xTxntEo8ggqNvNwglDxVruI8
         FZHgPB4kBz25nJM8xYCRupIDE7y9ZeA80IZTPCAO1zzHP7Q7oZlpPJNx3jywdW08
         FVpDu9KG2TsMQRs9XicqPTqf2jwMIJy7wytLPLp2yrxH//c8Djm4uinMN7vD2827
         UGG7PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgK/VrOqc4HbweMRo8u1crPOXMIT12Awm9
         WZPVO08b1jt9Se27zGwXPfJltzzWSKE8zRqdPFzLbLx5kI28M5VJvED2Fjz8M2s9
         2T4zvJFNhLx02La7mygqvAl/EryYzfq6ZhcUPbS1CbzZO008EqZuu/zqZbuVyQe7
         dfsJvPD3Oj0yU6w8wZWrPKH1pTwfHQY8QeGEO8X3hruvCu08gNeVPL11lTzTse48
         yPHgvA9zPbyyVKk8b/wavLNgbLu6AfM8a3DAPL0Upjwlz5M6NfuIO4IBuTpkxs48
         /+KpPMA54jwtYgQ9ImoFvbYTRrzKWds8PwSMuqd6nbuvJws9aJSIPFHluDyTK927
         lZMPPIkQ7rsyrc487wSPPCeFFbyW2sM8PQKHPMJV3jqi0Ue6xROpPG+QiDzzgvi7
         KR23PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgIvQFPWFG5rvDKKm8X+fLu1j/bLuq9wi9
         XTFjvAouKDyToNo6HQT4uyB187r/9Ry8iJOQO0vmc7zO6ZG8c00jvDo2ArzyEgG7
         ve7cPeCIGLzhhku8ekUbOx9X7DsGmcY6vqYrvLgGt7nb+r+7EqZuu/zqZbuVyQe7
         ETgbO/D3Oj2k9Mk8F3L4O1NVyDu5n9E6xRgmPNQmmLsQQM88RHRgPC41qbqPoI07
         2Gl0vA5lprw9WwI9ueqRu7NgbLt/b1k8Ney/PPF0gzzs8vo7ioe+O9Sfi7thcv48
         rImUPNPhLDxq2/Q7EMsdvFm+l7zt0yg8uq+sOtJKhTuSWbU72nOsPNerpTxRTHu8
         AmM6PKV1xTv/TT68dG37u/hyCrwQ42+79hfxPO4LjDniUka87TMQPUIrtzxX+Ug8
         jKVZPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7+zKO8HT6rvepRU7G0lkPeo3rDxClfS8
         vr4sugaSpTuelNs6P81NPWTkzDxglg49+ygxPSALaj2yoTu8JB1vvO/Ma7yiy4+8
         OQZsvPdIn7yX8KS7yKBZvY7nmjt1BtE8336SPWfNbT3aX405EqZuu+ub5juVyQe7
         fCEXPSykRjoggbk8lBsLPd9nlTyMzxc8AnIRvJ2rhTxNhlk9xTciPavMLT1BrvI8
         KPbLvIXjJD3+v9a7iKzoPLNgbLtn6JM8C8MzPAvDCz3n28U75hEMvU1L/Dxu8xA9
         nxzTPHZnozwuKYk8rCJJvITq7rpjll885OkOPKF+wbkbzm483caOPM12wTyXwiS8
         u/obvGHh6TsZ26M8a5C6PLxJUjwNPsY5TuhXPFCjKb0M90s9/0A3OzYrCTxVAtI7
         STxFPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqlqPPNbLdTy0pf28df4MvMArILyiwBk8
         XyaKPA7GFb2N8Gg9zayBu9ULBrxBzbe7JwAkPLdygby8KKK8JYpHvAdNOD2ALC89
         olRNvFK8pbz35Vq8WL66vHi9wroqplM75ExwPbS1Cbzb+r+7EqZuu/zqZbuVyQe7
         8IiGuxS8GrzyFMc8ZfF/OyURxzyAFYw8lJszvbAMgD2CTDa8rQUwuvzaP7wxJ2C8
         7mVqPHUJpry11UQ92KmHu7NgbLtlimy8YlfvPAbEt7s2mZc8K+EivW15QT1b6AU9
         9gbCPARwpDyNoWk8Tj53OpdXk7zHciY9dwwwPKWupLqzd508OFSjPGNCoTzVk4U8
         +B4KvffwKj2usqE8gZZTPPzt3DqUtpc8ffmMPDCYMb1OjGw9pjj8u0/vFzxPlp06
         kREEPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqK9vOowwK7wf0Sg8df4MvMArILyiwBk8
         c489PSlT4Du07CO889EqvKG6ObxDKhu8gfNMvKLS0ru/BmA8UTkYOpG42rtNiry7
         4Ks7OxX/lzx5xna75I1bPO7aJrzEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grwnboy85DdpvIIdpbzH9EE9kFDwO877QLw5e2O8+CMbvPzaP7wxJ2C8
         7mVqPBVGjDtHjB68jbsQvLNgbLtlimy8PR8EuwwgtLqIkgM9ktwpPBkjtLyjLVK7
         aWNYu5rEOLxglTS8UXEqPKLpSDwFDLi6P7Y+u6d6nbuSISu81OmQO1a/m7mBFyE9
         +6HTOwH97buJxHq8851QvFWXILx4i2q8T5pIPfDr8zsY7Su80FV3vNFCi7zEkyG8
         IPnWvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAghcHOuyQZF7wOOHk8pqN7u1KwJju3wge9
         z4ksu0/eMTsZiji8sjHUuYipk7tfb3i7o6csPBbtMT2iDwE8s0MzvBpJY7xNp4K8
         87pWvDtPlLwJXM67kDNOu0pG/LvhOee7BkNZupGK/Dvb+r+7EqZuu/zqZbuVyQe7
         XPgfPfD3Oj1g/ME8HOnVO2KDtjz48d07OLtyOxNZZLvOFcE8yaKjPMXCYTy/9aI8
         MeK1vKfz7TxGNpE7oKFBPLNgbLthc6E8Jaa+PLvKqjxR+2A5DaucOhICQLssCBk9
         kL63PLl9djy0DpE8LGJCvE/7DT3nDHI8dIrXO6d6nbsZ0lY8MZjjPBsQvzwpwia7
         MoATO/7XqruLNN883Il+PGRe6DuuucA8WnSVPLjq5DvrISC7VUlIPZ2cCj2ozZk8
         Bo/8PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgNZmSuihxL7x99Ek89UwEPPQNQTwgcQi9
         JBIgPaCf5zvkH3m8PvkbPdazKDxbifc7AYDoPCVigrzJpKG8WLW0PWEdBT2IOFm8
         MbpdvKTFr7xI2Fi8kDNOuwX3Wzx0wG27h3oevIIf5DzaX405EqZuu/zqZbuVyQe7
         ykf/uutIlDxsPc483K3hPMCPlLzkMr888TwLPAS1rrwpEe08Xq53PHEQTznvjw48
         vX10vDm9brx8TWe8nUw9u7NgbLtZ/048qNypPFxsmDw2N248o1EnPFmKuLzoBzc8
         xCftOx/Xm7uhFkq7vDibuXMIYLwavrC8VQZHO6P6YbrQAmG7Qi+BPGrvMjzweQY9
         O4TxO4+0wLxeWz68NO8BvISpK7zGEAK84gcOvMalETyVBIK8uFmDPK0rYjyPIp88
         bWZBPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgWfuePKMkj7vPUUW8df4MvMArILyiwBk8
         29mzuyRlpzvgDy08uVMzvAvrYLwXIze8BISVvNxuoLrSzjY8umDguyFEWruVNZM7
         SdoquzXOxjsZTZm7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grzlara8SXauvI8NAbuuFu27ENO3O3tkQzwVLoS85JPKvPzaP7wxJ2C8
         7mVqPJTMa7ua65e5NH4vvLNgbLtlimy8S6r0vBso17wR++e7QsfuO+K1EDwV/de7
         5FODvGj8Grwki9K7FsV8O1P+QDxhQ4w76ipMvKd6nbt35KA1qj6jvEpJa7xAswy8
         KqKdO17eWDxd24a8DOfIvISpK7z35ty81YD3uwmXwjtbMxs80YCAvHAgx7yQPSy8
         G8vavA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgYaydPK9birsVnEW8df4MvMArILyiwBk8
         JtTiuwcPrzvtsSI80101vEtZWbwPMDm8LMiqvMBbV7mORFs8kn0suyrdxbs+FvE6
         7FLLu2k2RDysid67rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxxQaq8AF+dvCtGBTzUswC80HS6O65uOjyQKYK8ThG9vPzaP7wxJ2C8
         7mVqPOlkcjmhdzS7w10qvLNgbLtlimy88Cq5vLiev7wVyAu8vrTbO3bV9TsBkiG8
         /qRVvKNOMLwM1EK87FRIPGBQizwcARO8tu6Ru6d6nbsgqEG8qwaYvMtEVrwHYA+8
         y2mmO7hPUzxuYoK8ZWe6vISpK7xmYtG8GxgHvIM6yDvRYBU84L55vEJxuryq6Ca8
         HXecvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgW6yFPFuqFLzO+4+7Ht0+PO/8kjylj9O8
         Dm47vB4SIzza5om6n8TmOk658bvRAo47XPckPHtynDxKf727GPIXvP2lRrzZgGC8
         X7PouxzY9juHXN87f84vvEuzljwGmcY6bVtSPCUacTvb+r+7EqZuu/zqZbuVyQe7
         ykf/uvqOoTwZ6m48psFOPCtGBTwJkT68ZgckPAC2qbsuFyI5wWs8PB6JTrugCIe6
         truJu6SZmTyiE4O8rc8KO7NgbLuq8qQ7CgmTO5byPjw1khu8+C6hO/jbQLvExdg6
         yC+7OzXqtruWroy7FoG4OkY4ljy5oVu8lZ3OO6d6nbvk/eC60/l0uZ9D3jvdiB67
         7qfNOxioJrwDAIY8RF+ZPHQIRzt9fsQ7YXIxvJPiFjxeLEy8LHeWOcTdUzy99mg8
         lwj6uQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgLYmzvKmp37qnJKk8df4MvMArILyiwBk8
         5N9qvGY2nTp1pRK8Ci26u3J2aTyPR2w8Id8oPAuY2jwY9pk8Y45MvOLrWbxw3jO8
         c7w1vMYSebyW59y5saHcvC8PqzyptSc9u1HmPE452jraX405EqZuu/zqZbuVyQe7
         BlOUOxS8GryOdUs8GmsHPLBhJjwvSES8QSoLu2wEybur0RC8LwWeO4epM7zKQ0C8
         OwbmO8uhtDzJslS8EMJGPLNgbLs4Eae7udYaPMsBkzv523S8yw/uOvjssbvIjsy7
         F5iyO6m0DrwjWOi7QeFYO7iinjwjsmm80hiFPKd6nbuN2pa6jLAqPPn35Dtp51q8
         DhQYu+xW1bnvHbq7p6b/O4HkjzwmUqA7augMvJqetzv8LVq8VVzqu0CagzsKjQM9
         A5PvOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgFMdJulkeFLxkCyg8gWJSPOo3rDz9ogW9
         RoMhvBP4yDuFAO675GQBPCzJ37tmL5C6sUA9PKpMP7xLjsa78HXsPKIOND3mzda7
         o/xKvFxMnLwnRgu8vFdXvIpfZDvILAk8ytYqPCIgwzzb+r+7EqZuu/zqZbuVyQe7
         /PJ6PHlbrTz8VpU8DQ5gPDZ9RzznolO8k6oHPPq6crsrC9g5kk6mO2X7pDu8Vk48
         OOZfvAQZRDxpIuq7vWA3PLNgbLvTx2M8xR1APKdS6DvyFIW80+9mO23S+Lr8XVy7
         kISwO40N/LqCyng7OUUtvKPw7Dz/CVq8ntrtO6d6nbv5kS48LdVoPIkpBDzdGW68
         ZmbqOiSx5DuuGCG8n7UHu7hhMbs7bBQ76k80vKeAyTtrzDC8uO/Wukh1EDv2zok8
         3LfQPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgA/MivIWSjLpSsx484I7UPFEbej3zecC8
         a+7wu5RJmLsbHp+7hhi4OiIafDwivyE8xpgyPPU8Hbw+6UE9mLPsPKDFJ7xAHmq8
         A2szvBChMLzstQS7QkUIvPjvEjsGmcY6JlIDPLgGt7nZO008EqZuu/zqZbuVyQe7
         vIKyPCdIDD0oaB48jfM2PLeYaDwYXiK8Dd9+u7o+trtlDHW7MRHCO2W2Xjzm/Jo8
         ZcbTvIg5B7yE/Iy8OfTUOwQJEjwW1/Y8DSmrPPqlgDuoDli8TyOwu+JCObvZDZW6
         0hZrO5+QsroPlzY6eRtdu91bLLxWKsa7ZRrQO1N5kTqmOCw7UqD6O+MsdjsM3F28
         /3VxvGnetTuVdBC7h+0FPLm/Gjv0raQ649ApvBhH7DtMbHa89xXmu+aarbvBXYc7
         x/8PPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAge/2dPLrfmbuh6z28df4MvMArILyiwBk8
         B46vu0wnsDuxxSg8qa40vA4FYryBPUW8w0qNvAWm4Dmag6o8pAqvusHUi7ueyj+7
         SoPgu5+cAzwffPC7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxuRm+8KSh8vN9nlTxHMtC7Dr2oO5itKjyJMye8vlBdvKEB1buRFuG7
         b74XPFmgxDt4Rie7HJsLvLNgbLuOVHK74bLVu5QaWrwrRne7oW7nO9Z7tDssVBg6
         iEdWOVrPpzrk06i6neI1O59QVzwL1d47Hk7NuKd6nbt8X4W79qCcuxRpwbrW2Qu8
         7LeZOwVtUzxYiXe8t6ikvD4OG7wO4Fu8Xng7Oz7DvDs24+Q71N27PLJjvTssQAy8
         rnnDug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgpMOZPD47ibvpfD+8df4MvMArILyiwBk8
         8JCsu1SfmjvGrSo8ov40vEu+XbxJ1Ee8lsSRvIPhdztBILM8IiTWuaPFELxRPA68
         uKi3u2542zrUF5+6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzV4uK7OyiXvNK9grtqEac5dudIO+q5nbqf+kI8h77Cuehd8rpm2bc6
         J+gvu6IVnjsGDd+7b/wavLNgbLtjdQs7K9GMO+artTrCoze75J+mu3xJmLukiHC7
         ZKAYvK1qNLwR3jC8IBQnPGFYTzsLeXO85yQrvKd6nbuXoji8YGdBvMIiFLz3RHE8
         VIWVOpI057xaLvU8RpsdPAiL3bsNGp07VeIWvOmenTvwY4Q72x03vDcMRrxG6wa8
         skOJuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgphMWPJs2BbycYEY6df4MvMArILyiwBk8
         TvJ8vLz13zuCy3+7Nc2au5vgLLys16u7IMFnO0ptbD1ThBS8XoFmvEh6c7zcG4G8
         E4hivET1irx1gie8bjpAuljjHjwODa+7mIPPOk452jrb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwYmMg8o8wCPKH1pTySFCq8YGnTO6W/wTsJN/+7uMGfu/zaP7wxJ2C8
         7mVqPHiUbD2pJpe8b/wavLNgbLtlimy8eEf1PJ4A0jk22C68MZjEOy36Mjyq8dS7
         wCIUvLdtPLw+piG8adUdPNrt9zwJP6S6W1YYvKd6nbtAY/K70A5HO1jrCrwRtTa8
         XDevO5O99Dvdr9+622V9uwiL3bsDvp48vnUcvGYO7TsRWY074aQlPIMnFjw3PiS8
         C1eNPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg64QYvEFvWLxPZrQ8u1crPGgvFT268Qi9
         hBX6u5kXKTy8A4m8bmyZPOLwCzzlRgw83i1KPHx/ez2Cs3q8BmtkvIhAarw1sHq8
         ThVfvN0Glry/9TG8euCqu0pG/LvhOee7u1HmPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvIHdLD0qmc482ieIPLIdWDhbnRW7HIMRPDF8Urz62L48uJ9iPOBPBjyU1cY8
         6+/zvMNqRD2gfI48UT0lvLNgbLtMaQk9HSrKPL9mlDwcao655u9AOxn8pLvp7bw8
         69OaPGsKdTzNVu088+4RvW8zMT2HrBI9xDXou/u5ObuWmSg9eK3cPA/3tDzsYxM7
         57mXOyJSYrtMDdA8LHeVPD4OG7zMIJY84kSgOx8tmjsqK+W7dgUnPPMZaDzePhy8
         iySPPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg8DtHO9q427tglZM7df4MvMArILyiwBk8
         Ygx+PM21I7sf+EU7ZT8tvO09TLz5Oi28uN+auvonWLyvwy28s/x9u38T7btD7l09
         qvW2uhoZ8rtCrTa8pgQ0PEpG/LvhOee7h3oevLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryTi8I8bmvzO4zOBzvU2wE8TExoO4GqTLt0NuU7KLY2PE0ZdzyZ7qo8
         I7uKvBYuHzwjGUg92pvsOrNgbLtHsbc8wvjbOy8uVTyaaKA7mM2tO/67qrphlqA8
         evOYPPy94TxYNA49aJULvZ4DKj3YbSk9z4adO/u5Obs9Yw09LxSSPAGpoTxKjtC5
         TdTuO63nr7tYts88/9PMPI83RzyBpcs6L2awOxrHsDuKqs677ciyO5ERlDxqeYw8
         yb7rOQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgmnKZPPZSjLt3TT28df4MvMArILyiwBk8
         H3avuzfMmDtHzCo8B8wzvKDoWLyq7kO8W7qWvJGJPbq0QAs86N9guzCPUrvzML06
         88Z9uZd8Qzw3Zf+7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grwe5by8yJqZvDZ9RzwSZPy79RmqO6/fADxJFky8TkeQvPzaP7wxJ2C8
         7mVqPK4x6LvplrS7UT0lvLNgbLtlimy8v43bvOTwkby4Gjq8B8mCulKIKDyQIFi8
         TUpivFJ0fLx8gpS8WHGkPEX9OrzA6Ic7bMM6vKd6nbtqs6W86TAiu/boOrweHy+8
         GQc3uwm0LDxsmza84RohvA/8D7zHNv47AgcrvCDqoTtkVfG5uwVlu56+h7vePhy8
         2FUavA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgUfmcO/Ssvbs0ywQ7df4MvMArILyiwBk8
         IRQMvEDobztCKYS5X/SXOrGhF7x9e4w881fxOVpYQrxvZH+8qQtFvEvB/Ll4Vt+7
         mfpVuzmR4bucSiY9WEyNus4AgzpL0lC5c/PRO1XeGrvb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GrzsCqQ7sWS4O7eYaDzrVhi8Jt+lOxv4aTurjgi8PvgzvPzaP7wxJ2C8
         7mVqPEA0HbwfkCG8UT0lvLNgbLtlimy87SA9vFLgJ7wmsSe8f8RFO/a8JDzZJTC8
         2TxivFpsZ7wgAIG8lfWQPLFcJ7wiB5o7NIg4vKd6nbtfyYq8ggzquzdWSLx6KQS8
         /i5BOzUsVjxbbmO8C+KWvISpK7wVyT286R4WvKDBqDtwkFY7qMzzu6fNMbyq6Ca8
         TlBhvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXc4ZOx9NFbw80/o7VXmGPPQNQTzDq5C6
         a/XOPCuNWDvReSq7pqjiO3p/Brt15w08S9ixPGj42zucK0+6LEAXuyiqwropXUS7
         LRvEOu0p8bvhP6E66UiUu84AgzoGmcY6dbIfu0452jr1nIo92KxVPVULkDyVyQe7
         ykf/uokiEjyLE2C8HBesPLeYaDzkrLw8vfQau2C/r7rQ1Ps8H2MPPSA6KT0Zp/o8
         qFsnvGrIq7vpQpg74LbzO09VCT4dIGA85FvJu51q/TwJw/A7911JvHxgbTyzLb48
         X0vBPKrdwDzoiJM80FdAvP8YCrz+NWU8TT8qPPsX2zwKDXw8meN2PCYktjz9yrQ7
         Xy7KO4hCl7sRoDg97WPsPMO6hDuKJLQ8v9+SPF0wobww26k8jbKNPMFJ4DwMy7k8
         qwNiuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2utYPHhjGrxtoLS6XYS6O+o3rDyIop68
         M3D7u2KtGjw9WGc6Wnw2PF44AbuILYw7cZ2UPElwv7u8EZO8GUwxvHHsk7uPqIC8
         4HdBvIqqQLznplU9DQiWvEyEDT0yQyU8JlIDPJGK/DvaX405EqZuu/zqZbuVyQe7
         fZdXPBxcFT0HQyk8poGcPKH1pTzYdhg7YUm1O1Fb67o1EpM8/sizPBmCmDzZytI8
         tJe/vJlkK7yg0FM8ioeturNgbLtmqcA832vAPBlWtDxvFoA4+l0+ujwR6jvn5qM8
         BnmpPGPErDzfzdU8nYWgvGfkhrytbRA9QGSHOqd6nbu3gMM8dAWVPLIytTxgTT28
         GGcSPOuolLo7UJE7jqEGPPMdm7uI0h08aiEjPJ0kx7vx6SM8UW5KPC0XlTxChOi7
         NHyHPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgb8yRO0QW9bv8z4Y7u1crPOqRCD3wOAa9
         9+yXPEUpk7hcA4E7n5AvPD2JtLuyUL+7Xe00PFKjYrwm7WK8dNUpvD1tUjxYAF49
         CpQ3vBorg7zc+xe8nD4pOk7OMrtbsw+8XX4QPFXeGrvb+r+7EqZuu/zqZbuVyQe7
         7T/NuxHDHj0gdME8qVRaPGKDtjx/gFA80ejkOQmbKjvf7aY8usmUPL2xhDwELic9
         L8Icvc1KorzdBLE9jbsQvLNgbLtghEc9m9zbPOtarjwAzYw7wTWUOzCyXzuPsK08
         0XO5PCkm/Txc8Dg9kR4cvZBsuryerDs9fRsBPKd6nbvRRCs9lFcKPdaGwzyzeEe6
         U4XSO4kApLvb4gE9I1ewPHOqXbsg36A8ofwyPJavZrtWmK07ItAaPHMtqjyOhdi7
         DTUXPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgavZYu/FeMbz63mo8df4MvMArILyiwBk8
         CBcvPfWnvTu5c6u8aPWXu2LuRbwQvr07AEK9O2ifWby/6YG8px86u1VoDTxFASU9
         4gkJPMFXLbyyM0W8aUlovHSHCjwyQyU8ao/SPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         BlOUOxS8Grxzv4w8S52zO7BhJjxwgxE9f3++O1SxrLxRyuU8f8mePEv53DpaZ807
         gaxNvLPYBry/bOo8h1hxO7NgbLvXif07zy0MPV6EpDzGpq48wGTmuyLW4LuoOBA9
         mf7HPEDqhDzg1lI8t74OvEqvYbxfaog8zV3sO/u5ObtS3gA8/PSTPErszTyhctM8
         bRoIO27Whrx9yRQ93naePFubBDsMtw89+LO5PHj2HTz2LEC8w3wkPS21xzyQ/gg8
         vS1TPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgLeNMu+h1Cbzr6j08gWJSPOo3rDzcSdS8
         QI1BPDnM2blgquq7nmaUPXCQHTxERd08BsUDPeaCPzzJqoo8ln9LvBGqabx44Xu8
         YhgzvJmed7zIoK88Te9tvFjjHjycWUE8fyNRO+ANVT3b+r+7EqZuu/zqZbuVyQe7
         ykf/unlbrTxQXYk8860DPR7ahDz/D8o8sGa0u6ckKbsGCHs9DFcQPdRerzzUSAk9
         LhDVvLotOLyoHzI7h1hxO7NgbLvvuyI95d+JPG0zET1fxOQ8esKovDMQMDwr+ac8
         IBUXPLpUOTv4wsE7fDgiuwkWjrzqkuU85Sqtuqd6nbsqmhU8rh1APGfP6TsaXOQ8
         y8dGu1+rc7xwQgQ9TaNfPIqgsbpsi2i7d5uqPNy++rxcGBc9FvmIPGyENzxPlp06
         I1opPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgeJTmu5IOGrxwTIM8df4MvMArILyiwBk8
         7X+EuxcsVDtr7T+8wYfculYfFrwtLwm8dvebus8NJbzf4Gq8JCZivFyEabxkIXK8
         TvGhu8BqLzwOLT096q0EO07OMrt0wG27yENMOrgGt7nXptE7EqZuu/zqZbuVyQe7
         7T/NuxS8GrzlBrg8AmO4Oud+DL1ey5m7AfR8O99bTLzFocG7KpmZO/zaP7wxJ2C8
         7mVqPCrlfrxzcLe8XbAMPbNgbLtlimy8uqfBPMy5pjoI1Fa8dEoXPNrvebwN5667
         Um4qO1J0fLx8gpS8WHGkPIG1uLzQWQW9zNOJPKd6nbtqs6W8Kgb1POHz0jpsWMW7
         UcA4O7hjBbx1AWi7VjGPO0kqGDwebB89MPfTu32rwTvjOWu8Kl24u2Z3TDsjx+k8
         3MNxPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgiQFtvKFdBTqp2kI8df4MvMArILyiwBk8
         aXQkvDvQkrseeba7+aqEOucn3zzFMaE8gSIiPAHbITw6LYi8TFlBvF2lzTtvCNk7
         zrhaOptiT7z/tQ07C5ETvE7OMrsGmcY6xgqrPE452jraX405EqZuu/zqZbuVyQe7
         ETgbOxS8GryJgwS8r8k2PB7ahDyW5mm8qjSNuyrAqrttAcC7XPnwOvzaP7wxJ2C8
         7mVqPEnDNTzcB6Q7nUw9u7NgbLtlimy8rmoAPHNs+zppu1C84kf1uzlpJ7mMsH47
         /ibvO5NNjrsNkqo6tVnEuowvgTqQALo8jJN8O6d6nbu/ob47BD5JOywDHTy7Olm8
         s2TVvC92NzzhQQ68A5FAuzed6LsEvwW8yhgQvO1sHzzISVq86tWOPGA6XjyQ/gg8
         LgFJPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg5jmtOxdzA7zrJII7u1crPO/8kjx5ngS9
         fPw6vHVmwjsBAF27fruCO+SSjbsUin477FqEO9kGHz3ehAu8SakhvB8ov7sjDCS8
         DzFXvIInk7y4WkC7nD4pOgl/ErwGmcY64EvsO0452jrb+r+7EqZuu/zqZbuVyQe7
         dfsJvMl9sDw7+I08c7LXO6H1pTxJpOi7EwnlO0M5pLt9WWs8Tt1TPMU6QDzWK348
         PnpmvJGP+TyjGki5GzXfO7NgbLsldQc8P68+PKHtTjzffwq8MrfTO/DWCrwHccw7
         lMALPOcoOjt3LoQ7q2oauwUr3TzhaVM8JniWPM7QijmHUua68ZZTPJ2NHzz5Nii8
         CKa3O/P/7rpO8ZA6o9THO3aSfjxUeVE82hnmOknQuTv4LgC8+RSPPMuSCzxUwy47
         MEjQuQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAglz6DOpUc0jvIM/u7I4/hO+o3rDzhTQa9
         cNAyvAcM7rvWh207LsPBu+o+iTlKL4o75yWSumtojTu0eF+8xEhbvJR+WLwyMEG8
         4EQkvFCcebseHRk96q0EO+7aJrx0wG27pnIcO1XeGrvb+r+7EqZuu/zqZbuVyQe7
         gOAQPBrlBj3+y688CUa5utn0xLvL1T+8sV7dulQ1H7tJqv+7z+lHuf/62br3g607
         QhWivFKy/ztX05K8AoWRPAQJEjyDdKs87fenPP5KDbokZ4686qeautm2STmCryi8
         BHyDOp9v/7tSb967A07Pul9/oLt0O5S8qKZzO1N5kTo9SEq6FgkGPGKylDsqkje8
         J6dJuwHLVTroBAW8nkrEumpbijylFbE8MyZUvOSEbju4uwu8V+vnunHVGTyozZk8
         6VaTPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgUgJGPNqIVzuPX2O8BjyQPNro9zwgTQe9
         p7nxu0e5rLuZoCY8strdO7t8DDx874s67iNaPCRsWrzeiqO8JGJsvH5bd7wuMHq8
         vzbJO7A55T22rBi8If2Iu2dXgjxL0lC5NgPWuqhEHzzb+r+7EqZuu/zqZbuVyQe7
         8IiGu/9PvTxsqMU87nNqPIzOBzuNN+e7dX3buvhcXTxUwBw6YN3TO0v53DpaZ807
         5xJfvLBxo7u8iJe8Ji/Fu7NgbLv+Hw08Q7e+PPsjFTw2QkC8LpVhOplkMjzL4RS8
         Z8kUvG95Fbw2Lw68cezjOzigz7sonPe7f2YqvKd6nbvgDgO8HbqTu/I7ybv7PGO8
         qmSkuyYQ9juCH7q7MUZsOqxmx7ss7v46qsJAuxbU2TtZhHo8rDL7OQBqczrD2827
         EbK7PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgvbsrPPBGSTvFAUm8df4MvMArILyiwBk8
         J4P8u11RaLsiWBA8lJGSuhgidTzDzsS7eiONO6q8cbzJiVu8NrCPO+80rD0HkTa8
         RFVSvF+rj7y7DVW8nD4pOni9wrpbsw+8yENMOpGK/Dvb+r+7EqZuu/zqZbuVyQe7
         ETgbOxS8GrxKecQ86M2RO7BhJjxyNiG8PQlku+QMEjwYPBS8BEqnu/zaP7wxJ2C8
         7mVqPGh3ary86UO8OloBvLNgbLtlimy8lZBnPLkVgrvYdk28AK70u7cVUDxlcIG8
         e5RXvFJ0fLx8gpS8WHGkPEQGGLuV3mO8rOMHvKd6nbtqs6W8BxEXvNFjQbytW2+8
         LkuevNFKBjwpH/K7dLDEOWav87ttHOI7bbq/u0osPDuBRLY79SofvDa62LsNpyM8
         9TrTuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg8fyUu2S6L7zkiHo8R215PO/8kjxrspO8
         WcwuvAoD1TtIJxq8XLsUPNCQ77s7qce4Xe00PPN1prtnl2O8VCE5vGO9HbyXG/a7
         EKQPu2px1bvT6Bs909wevB9X7DvILAk8XX4QPLgGt7kj0pg8EqZuu/zqZbuVyQe7
         gOAQPHFwezw5E008P5RSPLBhJjwGX128vmDAO8OGB7ve1qq7pQIru7g5XDv3g607
         +NAAvOYftrsoFbG7XxsROrNgbLvArDM87T3VO9RrcbthbHe8HnhzOy0MhzsbCRu8
         n/hbu/lQTbsEif+6+EcGO+/kJLxJzI67gNwsu/u5ObsVWLE6wCKcOfpI0roPGna8
         dIB2uxH+ljvskBa8qtg5ugiL3btLQq07I3FGvE7c5TvR9iS7ER3Yu4VAHLzyxQ47
         vP2Buw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgd5OZPN6Mhbs2HkG8df4MvMArILyiwBk8
         C63Zu+m+ozt8ASQ8voQzvLDISrwimzW8uAiWvBs0U7q745k8GTnAu2Nu1brtAPm6
         Yk0XuxdGCzwqFfy7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrySDp+8kZikvLeYaDwiksG7l0DYO63+Yjyneuu7v8tovPzaP7wxJ2C8
         7mVqPALnhzsSZwa8w10qvLNgbLtlimy8QIjFu/SaV7xi9Qu8F4HvOyQ1ijxbqVW8
         kXSCvIbVNrwmuCW86/IHPKp0izvxlUi8BAU6vKd6nbuN6A284QkKvNFKdbwWYOC7
         Lz3NO4fafjzQCd27PEdlvGwgJrx2XKa7+yriuzJ92jsi5y08+uvzu3v7aLyQPSy8
         2xjWuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgLDCQO5HZA7yN85s7l3mTO+qDczxPHgG9
         MiqCu35btjsrWAS7M2yBO4a6gjrnzJs896KgPHvtkbp0vpK8irdCvHnRPrxF2XO8
         u5gMvCpgZ7xbT1M9/9qYvPAegrsqplM7FFUAPZGK/DvXptE7d8LGPOub5juVyQe7
         vIKyPKHa+jzLQKA8qWxvPN9nlTwItxm8rDKxOwu0Gzv6jEW76l7EuqCcdDsOWd07
         NdZavFx0Mbr3U/a7T5jDOgQJEjyOmm08mzyVOYG3aLrrTP67Kf7wOwPmlzuDwAc8
         VjP5OoqLAzx5MYI8xIV8vNUC3LtnJNu6dQG2OZCSKbuc+688Bj1qO89fFTsXZEm8
         HkXFO28WATtDx9O7IaIOvBbkMDsXqgq7HdYKO9pDxDu41UM7NhEYPfDajTxe3q27
         dW8EPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgsFbAO09fHbxjvqg7df4MvMArILyiwBk8
         Q7mLvD205Dsobbe7fcRAvJLTQrzu80K85AW6vBR3SLuxln48hF6Ku8suIrxBm7y7
         fjQeu266zzyVpJi7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrysO4q8wDflvGKDtjy/scS7lYmpO7UO0rpzYhE9lpE3PGkuPTwMBJM8
         JIhxvP/1C7yyJgi8JVBmu7NgbLubvX08c1puPLFMRjwCF7W7SJ3eO46NPjpFwJQ8
         zL03POxogTwnya48uE+evO8wQLxahZI7q3OmO6M48rrJbsc894jZO3fBPDzC+lG8
         TkeHOxQgEboKjaA6SmawOwMBJjxrLnk8V3JYu4s0BjySrnO7LFRePew2UDwsQAy8
         ImmdPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgzzdBPNTT5ruVSS67u1crPOXMIT0H+Ae9
         0wWuO/6csTslJBw8/+IbPRP8obtFUoM7i+ybPGwvcrzTl5W85BFPvI8gET1Kk0Y9
         1K9jvI2Xn7zAZ068b86BOtI2O7xbsw+8EOB5POltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj0GLM48IdWyPCURxzyPjES6Cka2O/J3NDzZGKc8BqtuOkv53Dp3YUI8
         4a6WvNBmf7zhuDY9is0nvLNgbLu8wYQ8He0APEjDQTthwPW75HjNO5N9YDzNt6Q6
         8llDvJNG/rvfCsi6EPNdOmYccDvkiJY8L9RKvKd6nbuUYCE6f+ccvEvqP7w8sgK8
         dzaSO6hiQjwgvlO8Fd6RvFWXILwwpaS80+mQO7e6yjvzyvo7XP1uPW/G1DzePhy8
         rr0UPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfgEYPHe9cDvQhUK8df4MvMArILyiwBk8
         JioQvOKTMbtWH/Q7nkJyuiK0HjwOUK+73USpO59OX7wocyg92x6DPbHEGLxybnC8
         x2wlvORqYry5iU68bjpAuh9X7DtL0lC5fyNRO+ltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzNIbU81cYKPCtGBTx8qh68shnduz5EKDxGEiG8qy38u/zaP7wxJ2C8
         7mVqPB/WKLzqck68NH4vvLNgbLtlimy8yLrVO1TJqbvDW2O8q1+BvO1bSzwn6ke8
         VeHzu1J0fLx8gpS8WHGkPGglDrwJ0V68bnEHvKd6nbtqs6W87aDhu7Iqh7s89Uu8
         LJbEvKcDRzxdpw282q6Tu1WXILzvfMo67a/muxTFlzvUuQE8/OY+vOrybbyTNKO7
         VUS3vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgALG7OfQvubtad7o7o3szPeqRCD3GESS8
         TkQeOybCXrqACLC6OmDRPG/FljweVSg8TW7SPHit67uI05m8u/hCvJydQrupaz27
         Ye8tPeWolDwnOEC7LMBAvIpfZDsGmcY6bVtSPGMhgTwj0pg8EqZuu/zqZbuVyQe7
         gOAQPIF1BDzDKXk7yYnQPB7ahDz9T7O7xwFnOghuj7tdQoE8fhCJPLw5pjwZp/o8
         CT3TvLV9tjxp82G7Ju2CO7NgbLuj1g49KWllPNq2lDxTaDs7fPoYvM13HzzhaXs8
         yWGSPB0LrTxQiPM8iU7evJJ/hzyvgoI8qKZzO1N5kTqKHuE8NQDGPKS9nDxYciC8
         QBw2vK5NkDvOzYA7kGwyPEXp3bqtOpC7mvYlO5K3wTvV4dS7ggfgPM0svjzGipi7
         jQHLPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgvZ5pu0X3z7tgjyA8df4MvMArILyiwBk8
         ZGHHuhrJBbvMFa+7jaUjvGmVVbw4sjq8Ljo0vM6zhjyUbTG77tjFu6xJKLyeS1a8
         k/gSvDfCNjoH/hY83rgoPLjWqrvhOee7vqYrvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GrzevkU8Ab9uvN9nlTzRtvk6wG0Qu0jZg7vdzc87C2qeuX2YjDtKQWY8
         oDI9vEIRsTvxeIk7/tsVvLNgbLsLfZk8gAw+PJnHujlRqm45XfjZuxknPTumwbs7
         k/J1O50NqTpAsRc8G+YjvMlmHDm+VuQ7jMgWvKd6nbuUfhs8oIOiPIphzTvTEiO7
         ZfEou4HWqrq79hq7nufyuw/8D7z6E2M87ogPPD1gEbupeYU6xfWiPAa+RzxglgG8
         4e7BPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgoyDvO28qm7tGW6O6df4MvMArILyiwBk8
         XPDJu5vxEzuWkzk78nMivLSGELz9tNk7ziEFvCPDlbvrIh+8yn9Ru+P+wznjr1U8
         sGJeu0ISC7vsFZc7hdUGPM4AgzrhOee7vqYrvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         8IiGuxS8Grzk64y8is4IvN9nlTysddS74k6BO996ETxa6Wm81A6DvPzaP7wxJ2C8
         7mVqPJTGp7sP51a7X85Ru7NgbLtlimy8T5g+vFNYibyRwgi8Hn13O8h0Nzyww4y6
         LkuCu2HH5rv1bRC81myxO09UK7w37Ag85/QDvKd6nbsowha8WEIkO5yjErsl1PK7
         m6JKO414LjyahUC8HsU+vBbkMDuvSYe8eBEEOsY+wTu0/Ps7PocGPET/s7vePhy8
         FG5Wuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgctSQuzaSwrssfiU8df4MvMArILyiwBk8
         E4Kvu4unibqS16m7BF/VOyht5rvmAIi7WFidO1mIU7zkeoO8aU4KvCk1jTx0Jic9
         ntoHvFEShbzULXS7sZSfu4GO07vhOee7q3SkPOltj7vXptE7EqZuu/zqZbuVyQe7
         YaFcORS8Grx4RmY8jc4IPKH1pTydtE+59KlMO57/ATpZbYI8E/UWPLvecLq2XXs7
         dE+Fu83UgrwPYtY8y/Hju7NgbLvuejs7xQ/MPOi4UjxOm7W7dZA4O2aZtjrAD5M7
         /6FXOnCCFbtit+u6PvrKuuWGZ7yF3dQ8PtsivKd6nbtcf1C7bmoPPDpULTtg5Bi8
         zvYTO8wDIDu4JKG7Toqtu1WXILyaxrE4D2lKPJl1mjumbhq7+rMKPZi3vTwsQAy8
         GkH7PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgpcufO+mtF7wZobg7L8zKPNro9zyEb7G8
         DtkAvD4x7jvehIK7Ldb2PHVMLzs4Xgw8qPf0PAkMTbsCo1+8qihrvBtoJryGoWW8
         0W1NvFFyfrySjlw9/9qYvKvyfrkGcF08FFUAPdKf0zzb+r+7EqZuu/zqZbuVyQe7
         dfsJvLUqhDwO5Y08xsvtPCURxzzTW4A4YejRO2zcXzt0z648cb2YPL2xhDx5AJc8
         gcUHvb3eWry/61c94RwgvLNgbLsXPNg8lHigPA+6uDwYjbm7s4i+O6O8BTxiFik8
         1E5LO5/PmbrBBeA4UIjzuypWYLyPrAo9P/ATvKd6nbsNcdM6ewtvPMFutzvxlBy8
         idC2O4dGFzwxwkA5aQQxuA/8D7zBNDY8kLP3O5e52jv3mSi7mV8nPd7tCT3ePhy8
         GnjqPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgxtszO25J27uwcps7df4MvMArILyiwBk8
         sZJSPEEOBbuxuQ07wZISvDGgSryQD0C8TbLmu5Cok7sONlQ8uYB0O6XmoTybLhu8
         IRntu2VojLuoQZ+7/+dVPO7aJrzEySu89NI4vLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grzo6Sg8+8U5u48NAbtl2pU7iWmdO+LZzrvVkIM8urJJPGqmGzwA0so8
         0ayevDoMe7xaUKO8q3oGvLNgbLspwAo9r3qSOy37eTylYyc82jUFPNXXKLxGfK08
         gC6HPASEWDwmIs08K4j1vMOHpbyZsrG8IDKuu6d6nbuidAU925emPKUJnDyf+1S6
         V9TiO7DCxLu8gwg9dHXYPCEwpruYJWI8xxRqOdf3HzymJvq7mW2iPFRZpDz6HzG7
         tzCiPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg9fPYO6j/0bsxqpE6dCppPdro9zyeRrK7
         M3jMO4B/7Tq2Wbc7fuL5PLumqDy1cbk8D5wXPd7UMzxnr0i6ZhZIO7uMibsFkqe7
         Rf/sO7FojLywIZm5H9stvT0/Mzx1BtE8L+sGPTCORD31nIo9CCLdPeub5juVyQe7
         O88oPdJvajuQfwK8aIUCPR7ahDwMY2Y7zwQPu3s55jsrtQc9BHodPWSTbj0qNR89
         gTBRvL+9WbsX3oS7joi6PBuVrzxke4o8r8HpOo8BCT31l8074daFvNeyxjzShsQ8
         8szJPIT+6Dwnya48UxQFvAQnC7wx/Ys8FgQoPOdSijyNnWw88rR1PK2HujzWLVO8
         +DYtvARADDxCMQw8GjufPDZM3Tv04QA8AZZbPDb3yLxukws93740PFffkTyqqQM8
         HbsPPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVJ/iu+X+Srw5a5w8df4MvMArILyiwBk8
         E1M4vEmTFzy31ka8ag5QuyxMLryis1E85ApMu0amsrsVqmu8zfdQvKrCQ7woJFK8
         CR0+vNEtz7ul7049sizcOni9wroqplM7fyNRO7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzpKbU8YOq6Ot9nlTwu28i6YAjwOwOueLvH6Mc8WimtPNnnajx5AJc8
         8YSQvPFihrzuzyW8Ya2wu7NgbLs+JO48nQsNPMyWvzzVhOy6kVLTuRBDUzzgxZU8
         atqhPEXMmDxPLZs85ZqHvIqIbbyg6LI8PR65OqMIALtczY48PQ9PPCY3rDzCXTu8
         3RZFPBQbtTtTuAc7zY46PCkeMrrlYTW8fXYYPAzIF7zSwmQ8oo3VPIKTpzwn2e27
         9jASPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgjBEYu/CYL7yBC1s8df4MvMArILyiwBk8
         weowPQkJwjvJw5W8bTiOu9GDQrxmOMA7if0VPFE3fbym75+85dE9vLq66jyGfT49
         VBmOufeTlbwsole8gkWyvCE9tTxvhnk88n3zPKhs0bvb+r+7EqZuu/zqZbuVyQe7
         gOAQPBS8GryV67k82qffOytGBTwnLDU9z5bbO39xu7wCmiK8VksOufzaP7wxJ2C8
         7mVqPFq1jLy1cvA86tF6u7NgbLtlimy8SBWMPKzpEDqeavU8/a6HuesFzbznBIc8
         RDoePF9ggjsg1QY7bFRgu4F+TrzxYBw8WJQNOvz3STu4kE460gE5PFYTDzwz3gY9
         6kf4O3jG4bwxUzS8iyt6u9l40rsZhE08Aj4kPXqVgjuzYuW80EJ8uqVmBLv64I27
         F58Quw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgM6EkO9/o6Ltyc7A7QPYfPdro9zxCnX+8
         D9yYPINon7l/jE47WnOHPY0ZBz0UAFU9RWwnPektMz25vH68glw5vEXyEbxS0Be8
         NA5WvBkAmrw2xru6gRYavbjWqrsyQyU8tp2IPXGPAj3b+r+7EqZuu/zqZbuVyQe7
         vIKyPPecCjzPjYs8gmwgPd9nlTy+8CU8WgSHvLkinzzhU1I9ykolPfF3OD2Ho/48
         QiGivKyNzzwpafm7AJeoPLNgbLvlwIU8OF4zPKezFT3XZFw7bboIvb61/zyssAM9
         7ErfPGCkrzyEBnw8iagWvBlkGrr+I0M8vmxjPJCSKbsW2Ug8vu1mPE1ExTxxoQa8
         CwGhvHCWKTzoGQg9528JPVEo4Dyijgs81IFKPDvvI71IuUc9DBtWO7I4ADzFGnG7
         fqNMPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgIoCaOuQA8btyl947zAtuPeo3rDzk9hu8
         GFcvu+7sQTtYv027JTrCPA2CZTx7D0k8ejARPcOo/TyvDbq6+LMCu+yxBrxL5yO8
         YCHVu/54X7yXuua7mEQvvR9X7DvZpBI9S4ENPYAOND3OH3w9d8LGPFULkDyVyQe7
         G6YxPS1BzjmxBhI8oqTKPN9nlTwjioI6z76QvP4rmTwQ0C88nEmjPC235DxwSF48
         HYMqu0GIWTt9YGK5oKFBPLNgbLuCxog8wta+OrUrmDwYAfu5uGiWvK+wxjz36EQ8
         wzyyPBQpxTyyNk488NX7ux4bdDsApg88guE0PDlmF7u6wiU8t0BWO6AwnTzc+/a7
         VsoQvJqCEDyACIs8OVXiPGpbijxGZ8c6K2MMPF8IFr2LKC89WYsavDPCm7v3McO7
         WKI5PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgyf6zOiQHJ7zy7x08df4MvMArILyiwBk8
         kd46PeHDwjsw5AC8EdQxvF2mJbwNKCG8edlTvP4A07s7wbQ806P+O0mRsLsQN8W6
         7TZsu9B3AzsCvIi7U/ZEPEpG/Ltbsw+8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GryGVHO8K/S+vHroZrw390A9kcvoO9TNCrxP94O8dqOQvPzaP7wxJ2C8
         7mVqPLqn3LsmgZu74RwgvLNgbLtlimy85Nj5vBL607z/Ljk9zp4DPJAphLywUaO8
         vImUvFJ0fLx8gpS8WHGkPHT19Ls3Qfi7uSZIvKd6nbtqs6W8wOjpvA3yqrzLbRg9
         SzXJO4X79Lt9km+8XyttvA/8D7ySUJy8xZxAPZcl8Ds6UB68KSCAvByJkbzEkyG8
         TRXkvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAguIsEPAcxUbtYp2m7uP6ZPOVyxTzCiwa9
         oFgDvOv4GztXnwU7eIkhPGZLSzz3USu77vKLPAYJE7wlEYu8k0BTvA9Gc7z6voG8
         mSw6vJ0atz1CNLw7rMypvAX3WzwTzEM9dbIfu/lOGz3b+r+7EqZuu/zqZbuVyQe7
         /PJ6PFB5ijy9sbU8aPyHPLIdWDh6V/67ZGHHO+6NUDvRx1C7o7CsO1LbdjqDsxs7
         xTpcvNs6jDvqDxq8+d4iPLNgbLv3KKk7IZSHPBk6vTvKmi68vLNYPLINIzuvwXK7
         fJ/IO0RO7bsIaaq7OCteO7nj6DzWwFe7/10juqd6nbt8H7w3oQs6PNKPCzzvpsS7
         ZoSEPBohQTtDVj27XrT2O6XATDwuJQo8IgYvvBzWJzu62Uc66FwBvPa4UjvD2827
         jn+oPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg5opyOjpd67sJv987acGjPN+t3jzJ2fm8
         TqGZPNGpSbtH1eo6P6ZxPXOvrDxM4xg9kC4EPdYoe7z06he8S/65PRUyuTzhX2y8
         DkdivHFRrbwDylq86VXRvBQ8Nj1vhnk8c/PRO9GOIz3b+r+7EqZuu/zqZbuVyQe7
         BArbO+tIlDwxyq88XBUHPbBhJjyPMh88fMqSO4p4WruANf881c2rPLg5XDviXUY8
         qc6RvO0sajqfawE8rc8KO7NgbLs/zI481jZvPBWwszxsDwM88wgtPF1s1rv/tHQ8
         Qt+CPAeocTzeG5k8qepZvJVIjDzpYp47UmElOqd6nbsbJ7M8LvYwPBNJjzy5MMI8
         XKcNPI8gU7yqO3w80a1LPFBCsbsElAM9lAAkvMme6LoVSgo7gfOqOs77eDzaUC48
         9HAsvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6E0ePCVv6LtWY0u68rgpPeVyxTyYtxS8
         BJn6u2r6sTub/ZU6XZ0fPBRYyzwTIIY7h4OqPAsIwzyUeh+8TQoAuzibsrsEUCS8
         YN4rvMVxg7zI5O072yjUvB9X7Dtvhnk8W15PPeltj7sj0pg8EqZuu/zqZbuVyQe7
         7T/Nu2JTozvBGOU71vynPN9nlTxw0Oi6EnwFvLsOFjxYD048tC67PESg/jwA0so8
         5lYSvAMqmTrbIRs8VrPKO7NgbLs/fJ88WQthuxfmnDzNgwM7bIQuvLcqljzZIlU8
         0oSOPK3sfTylwp48vN2EvKMYEbp8G5o8XrmyO6d6nbvKs7w8qm2gPD+zhTzbP0+8
         paU1vORr/DuidWW76HBEPBqKKzwyUBK8pkrpO9qm7bwkRwg9tjx7uycSvTuTc0a7
         kEGFPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgxDIIPC/tKLx+7Hg7mdykuwyeDLoYJF46
         lyS9OslRHDw9ukO6hikiu2uwZTvzfO+6mUtdPEcWJ7y9Zhy8oCexuyhUxTtdRsc8
         EaHFO3ldo7tojpq7dBi1vD0/MzwL8LQ88n3zPLgGt7ljtxc9d8LGPPzqZbuVyQe7
         ykf/uvD3Oj0LLAs7P5RSPN9nlTzgYrO5jCwAvEE/fTxfhCc8ieyxPHQA5zwyC4s8
         nOsmvLJxbLxeBCY7rvCrO7NgbLusV5E8UL/DupLNsDziJD67faAYvKhS4zyTSZ87
         viqHPLbzqDweASI8/rygOSXgiLyDJaw8/WAGPE0OVboWPWE7clOyOmAFgjzpqUG8
         GVGhO/gr/TvMkbE65MKWPK0VvDvsBGq8+z7xO69fD70mviU91jyVu1Oa9TbFGnG7
         Z1cZPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg4A0VPcCXuby+8+y7df4MvMArILyiwBk8
         ZT5BvGdL2jyEzwS6qT4FvJim7rroShm717eqOsQt8buXjce740uEO4p4sTzJDAQ7
         SCCvO9Kq0Lv51Oa7Jt/4vFlWAz0L8LQ8BkNZuultj7tZBss8EqZuu+ub5juVyQe7
         SZPUPRS8GrzXVMm7CSBVvHroZrzU9V28S6L1PHpCl7mzvj+85E0rO/zaP7wxJ2C8
         7mVqPGWkWbwzxQo8fdv3PbNgbLtlimy8duvWuxKvfrzZLJG8DKECPacsDLvdWHW8
         wBfgONuQarzqgIe8ncKXPJMHzrtWZig6pljEPad6nbvEaJe8fJ7Cu5g8frwIIWy8
         S8vVPLwuVTpGsTe8aHLNOGNA6z23Hu67Gs5rvO9U6DzGAnu72loxvAMViDuUvLs9
         s8lLuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQktdPLdtiLtbmOu7df4MvMArILyiwBk8
         iH0gu5Tg8TqmQhw8QwEevJdkN7zmqzu8U6GTvC0WBbwEcx87MCtnO6aWWjvBfQU8
         ZQlOPK3vO7oL2B+8rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryibHS7jFpZvLeYaDwj3Ku776a9O0gK9TvcdTW7jniDOvzaP7wxJ2C8
         7mVqPLs9xjxbB9s66rDZu7NgbLtlimy8XVgtPCiqZzvM63e8bukEPRFJgzvxej28
         mHBEPFJ0fLx8gpS8WHGkPFoagryLMBs9kcZkO6d6nbtqs6W8QAaPPAxKJbzCqzW8
         GD2uPLjOmjv+gJi70C5IPIqgsbpprfE7kb5AvAjPtTyusoA6KE8OvKBU0zsB/Iy6
         yhofPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgbQ8VPflzuLwp1fG7df4MvMArILyiwBk8
         A8BFvInX2jyIkFq5xm4fvKnAwLv8UB28BGbEuzhKt7tuQB08mA/SPGyclzq6DXu7
         nBoHuxuaP7s4qA28WEyNui8PqzxL0lC5vqYrvKhs0bvb+r+7EqZuu/zqZbuVyQe7
         gOAQPBS8Grxr6Na7OyiXvMCPlLxcGWW8hKfqPNzdsrpIT1a8zBS4u/zaP7wxJ2C8
         7mVqPN/3OLyW1lG8S1JJPLNgbLtlimy8MgOHu1vUgry+MpC85hPdPCfHEjpoSI68
         Ls81vFJ0fLx8gpS8WHGkPKBTVryZRaK8FOBYO6d6nbtqs6W82Gv/u+S9mrwYUYO8
         /NCJPNPz3btzJDm858zuuyEU47timI88HVpovPrN+jzPE9a6z8xjvCQbwbtK4RA9
         +vEDvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+SyzOnAdKbyRPSA8df4MvMArILyiwBk8
         I149PWN82jsT1Am8PiwzvD3tOrzevC2895BdvMwQbLtXyFg8+CLruvdIObsUkEG7
         1/WlOXGHvjuPO+a6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwKIpu8OyiXvPbMRbxWeEU9+GvvO0G8DbzDXIS8776SvPzaP7wxJ2C8
         7mVqPHZsgbuvvsK7UT0lvLNgbLtlimy8VXn+vPuL17xUkjw9YNMIPFOS17sdk2K8
         mXlgvCjV87srbCe8DkFAPP5kW7vnehe8P2UJvKd6nbsswGO8Z6gKvdE5u7xhISY9
         cSPbOwjVorsAIoa8HuiOvFWXILzn0P+8ceM/PZfb+jszBRm8lz4avDdgN7zePhy8
         O4qRvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg8hcVu7a6Kbx/LVQ8DxiLufQNQTxZDQa9
         TFQvPb8CiDu0TIi8/UvHO8jNrbsNNBU8nqSRPKJBNbyc2qC8GncmvCzCf7stLxa7
         ueoPvAZJjrzao0c9m6rnuj0/MzwqplM7FIqEu5GK/Dvb+r+7EqZuu/zqZbuVyQe7
         7T/Nu/D3Oj2CmL08TrePPLBhJjxHpe88eXOUORSYLLz8PoU8X4xWPC41qbr3g607
         l4xsvCx8WrwkkoM72Moou7NgbLsti3A8PJLUPN+WfDwTEGk8VuHcu3tIPDqOnhg9
         4qe/PIihGjzD3pc8S86bvKQcPjwfJqm7Ff6lOqd6nbsq4ro89YQxPN7YzTxST8Q8
         obmuOraSy7kCDZc8wzNdPFo9G7u61qA8jM0HPR5mHruhIKC8B2BWPRStwDyTc0a7
         31QuPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg19EjO6Xq7jug/CG8df4MvMArILyiwBk8
         X5NxvIYTBjs9ukO6Huf1u2mhgDxN2hS8etLku1mCqrtp/Ry8hsoFu73j0TwttmC1
         xRbBu5JhO7zWXnE7ITDVO3i9wrrhOee77jq5u6hs0bvb+r+7EqZuu/zqZbuVyQe7
         8IiGuxS8GrxVfYG8CdWau7BhJjxkY4O8XRmRO5buDjkUu028PttevPzaP7wxJ2C8
         7mVqPIsaBbyw+FM7UT0lvLNgbLtlimy82n06O+01LLwRGp28hv4IPC5iojpaToy8
         QoNnvFJ0fLx8gpS8WHGkPNakGrydFQ07nEY5vKd6nbtqs6W8WKICNuC4JrxIMou8
         x1IFvPl7ajvBLEa8E37Juz4OG7xRHPe7NzaKvJLDgTxFab+77aNUvPIQjbz46Ra8
         yW/7Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg9BaqPM7ljbyxSA06df4MvMArILyiwBk8
         imBLvOVdiDznnVq7H7l6u4FEDTtavQa8XFqcOhoW6TxpUIK8DyhUvPFdcbzsfIO8
         mhBOvJJchrzQMMs8bwQhu7aST7zhOee7TvnLPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grwlmso8X96rOx7ahDy3PvG7mJKDPPbGebscFNM85/GAPDlsTDyrdb07
         eE1Ku21pyDyQ6pq8fmymu7NgbLsj+cC7Pw2mPEOEgzxosWS7hO+fO+qn0LhSpoc8
         sio3PD/KsDttfd87+ODIu5YvAjsh0gU8JGWWu6d6nbsqGsk7d29BPIZjUDwZT1q8
         1KS9u83ttztfLA47yR0NPAAZBbsHNKA7+3X1uq+MXzw3mWa7bqsLPcUBzjwriLi7
         7JVfPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgDpaDO7DGIrsUtlW6GoStPGJqLj2PhAe9
         L/NNPHGSRLxPME489k7lPLsMCT0qtI47heS6PKzBVLwRugE+ancPvJgcbrzKcYa8
         msFkvCnImbwjpk28kDNOu47nmjuYzfq6UU4RvIAOND3b+r+7EqZuu/zqZbuVyQe7
         7T/NuwaF5TwvG8s8TmTLPEkehjsfaAM8SblkvN1pZzw8Gmo8OaRiPI9V+jss8qY8
         J9NbvHGfADs4LeG5clEfO7NgbLvlRIE8HSLfO43+aDwmIvs78rasvEsakTzmYNM7
         TQcLPG6KFTmFTMg6eb9du6+uDjytRQu89lxou6d6nbtqgCs74M8SvPanGzySSEW6
         75zzvNsSlzxFRVY8+G2pPJBTCjwJ+A08e9EHPLGCTDxQ2oK7FM/BPCsRnzwB/Iy6
         BUudOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgw14APAdj3bt26OQ5BjyQPNro9zzLkwW9
         beYvPFq39zps6d47/QkJPfe/Mzxu4T07iFy+PEGOYryLcou8W0ZivCLcdLzd6Ya8
         syMUPsU1bLy22j+8kDNOu6vyfrlL0lC5NgPWujGf9Dzb+r+7EqZuu/zqZbuVyQe7
         8IiGu/9PvTwpRcU8ts/MPDZ9Rzwjzlk7gZYNPKBLGDs/nIU8+6F9PL2xhDyfB488
         htZ2vDkxRryt+xE7Ji/Fu7NgbLuOk7Q8DIpgPActgzzA9YQ7syP2O+mHLTyTTIA8
         bqJvPAVmhTyc5Wc8BbtTvI9+E7uEQji8JlGbuqd6nbs8SzM8nUbhOuuVfDyvtl68
         vtEwPI1CYDv18g88zhlWPEXp3boViHc7GquHPIT2hzva06Q7EPCzu0GLPbvGipi7
         JIGwuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgP6Z5PJ7rJbxI3xm7VXmGPPQNQTyNRwm8
         sVsGvNztRzzvzou6eeyzPIRtFTxxcJg8RUOiPCZINry8yY68pW/cuwvwwLvo+l08
         qcP9PDS8Kbx1xhA8FTt5vCGbRzxvhnk8PhyKPBOhkTzaX405EqZuu/zqZbuVyQe7
         dfsJvIkiEjzpuBy60a6kPDZ9Rzwcmwy7BQn3O/UrUjvZlls84MlhPAZ3wzsvbDY8
         hMmKvCmsW7xGuBI8rjLuu7NgbLuOgJQ8mHBVPAmJbjw8PUY7EcwrPCbrHTyuQ2o8
         JPhkPO7eMDw4ojI8I5E8vAAqzrv3qEi8Qekmu6d6nbs++TU88b4jOWflcDyDGYa8
         njEwPG02aTtcmDa8leiTOpX5hLvAWkK8xedsPOdugzvWPEM7YMcoPAvBEzz46Ra8
         xnmXOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgY5b6OxodErwskD07ppn7POo3rDzUKJi8
         ybnGO0md/juoiNw6tk4LPd0XizyjsIY8YlvVPFUz2rvX45y8C05qvIrKO7wV8P67
         aewevFnuVLxmeFw9E93IvD0/MzycWUE8ga0aPWdDYTwj0pg8EqZuu/zqZbuVyQe7
         ykf/uvaQ7TtEKE48sc3cPLeYaDyHspw7TzW7O2npmDu7xPk8QjmsPL2xhDwA0so8
         2WXRvPEp2Lt1Fc+7ueqRu7NgbLu5Pd88ObuUPMwquzxQsUo7QaYiPJw51DscSbs8
         LMqfPHwAkTz9u6Y8Au25vNFEF7zJo1e8WpZNu6d6nbsJfbk81U9NPHa1rTzPaWO8
         +rk8PKPcuTv9BKk7xcc8PBWGR7uj6Za7Bu0iPFy+9ztvX7K45DAjPejt5TzD2827
         3+2JPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCjSaO4EvtbusEe86R215POVyxTxKqgW9
         SvMHPJCYA7uc2Z07SpcTPamsgzrhZyK7AeO+PGf/dbyyh6a8oz1tvDOGf7x8k+k8
         6D6XPUmqTbzyIPy7Qiy2u47nmjsGmcY6W5PTu1hOPD3b+r+7EqZuu/zqZbuVyQe7
         8IiGu53Zqjx+kcE8YEDRPB7ahDxay4I7KCIju7c4fDuNhrQ8sdCIPNtfSTyWT1Y8
         a2OevAYEMbyYi5a7XxsROrNgbLsut0o8qCR6PKZImDyn5x085IOZuyu4AjyB0cI8
         idiwPDcXhzxABrA8VK/YvO8xg7xMtJo56pl5O6d6nbsoztE8jEfaPIafvzw3R9e7
         E89NvFPRCzzESLI87CGgPHQIRzs6Umw6k1AyPP7TujsAoQ+74pujPEL7rDxVAtI7
         LEiNPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg5ymUO1+wg7uKzMY5uP6ZPN+t3jzPSAe9
         BLuSPOkmG7wf5kk8ffeDPE0TBz3POeY7mp+XPNuLaLyBMVK8NiHSPaxZ0Tsg92y8
         c7Y9vFnoh7wsEze86UiUu/jvEjtL0lC5yOvtu6jOKz3aX405EqZuu+ub5juVyQe7
         ykf/uoYYnjzgDsI8PgSTPHOxJLzj2ks8vcixvMhrlDyA0Tk8J392PAYyfTyfB488
         vymfvNWwcbwXNkG8OfTUO7NgbLsBA1I8q+cLPIU4djxPWBk8LEzZvGt/qTyWGoU7
         Nt4SPIMu27lxRPY5Lv5Cuyu6GrwsFzm88rozuqd6nbvP2O06XO0cvM/CGDwRVSo8
         PwYOPB7fYztV15I7qRkUPJTB/rvk4OU5ZRNeOyiIg73UsQs9lkoDPILWkjxxpEM8
         qvizuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgV11EOzi8K7wdFAw8gWJSPOo3rDyoqCq6
         VE5FO7T2BDy8xcS7Dy4MPAf+I7uI0xA8STKQPKeDHDzH0hm8rYP3uzWpG7w7xF48
         2FxEPCXfJrzDWLy7gkWyvB9X7Dt1BtE8JlIDPNKf0zzZO0082KxVPfzqZbuVyQe7
         nEoOPXlbrTy2fES8h/OJPFNVyDscnYQ7LhgNPDYpJLyTRMw8DcPvPAl3KD0fwN48
         BmUGvK42kzzIvLk85cWbPLNgbLvRS2g8IRG5uw6P3zy0CIc8Ftj1Ovrd+bsxCtY8
         Qg3mPA/VMz1AX848eSPJu6LmzTuQAeI87A98PPz3STtP/iI8+id9OnF73jykCr88
         uhayO9Cvf7y7Wrw8numhPMO6hDv74Zg8/Ky4OsOUlzsq8B670kGMPERB/zz2zok8
         IlWYvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgPyG0PMttLbygIfu76BQbPe/8kjw/ZPq7
         rn40OyL+njwqvDM8SzJnPLIoejxfAFA9E0/ZPOiGhzyafBu8Vzf0u4rB6rszVto7
         57iYO1fvTLy8Toy7ZbwfvepScDyqEd88L+sGPflOGz0dRLA92KxVPfzqZbuVyQe7
         vIKyPBM9Vju/bwa8rpamPDZ9RzzB2N870WZcPOKCizs0L9M8VjcEPWP1dj36TwE9
         Unq5u6HAwTzRvzM76LOEPLNgbLvVMxc8n3MbvPoR5zyAggU8UZLuOjeZgTn74gQ9
         9PAVPUE7gD2Enys9B02ovJq9SjzRtI08c0C9PFG5MzzKprk8R1vKuU+sCT3j+Ys5
         pOcCPG87vbuEIME81qsKPXjKBDxyGka8kbDAO1/wSTwDFn47yxSUPJguBj19xvE8
         avZDOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/dY3O/fHJbxFcwg8u1crPOXMIT3O/Ai9
         ETSmPFuH5js1gKG7MVzBPNuXJbyI13S7Xy2IPEYIbLx1jIG8NyklvDW+cj2i0JU8
         1uZEvHSbhLxkjzi8sZSfu0pG/Ltbsw+8hSXZPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         8IiGu/D3Oj087Ms8omiZPKH1pTxn+E48ii0VPG+7w7vOfdg8YrKMPJV4Tzy63L48
         rZhEvICVczupseQ82Moou7NgbLs8cKQ83zh9PHgulTwlezk8MFn2O3HW7Ld7CfE8
         famrPF6QxjwxI+Q8ZxNtvMOa8zpt0oU8n/C4Ozl+Kjw719g8DPxQOzQBpDx11P87
         YUcsPP0YA7t360w9TtsTPbm/Gjt+B0C6VdaQOq5cvDqVz7e7TgJovFQhe7w3PiS8
         tkNHOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAguzCmO5inEryZd6g7VXmGPO/8kjy/FjS6
         xQzmOju60TuYh/e6dp1kPNFEdjy3yqo8Rq6gPNIJSrz4G2y86vbduwTOxLuC0c48
         16L6umj4KLzPA4c8IQrGvD7hoDxL0lC5xgqrPAdEQDxZBss8EqZuu+ub5juVyQe7
         XPgfPf8YaDzwDGK84N6aPLBhJjzU5rM6e1A2vIuFpDtm65U8b5T4PNjEej1BrvI8
         E4sZvDJ6b7zwm4c8VPi3PAQJEjyEJtc7k2cxvICC2zzszYk6P4flukddtjnadvo8
         TRMXPTTsjD2HpCI9C+aCvKoNfLyIO808KbmxPPu5ObsZuoc8eRfAu32rDD0AU7S6
         aKYCPL7MprvsQ5E8UjzlPCMymDz3j0e8/4X7upz+H73DUaE8J8FPPAPp3TxjG/c8
         1kb+uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgFyFuOwbXzDpSr5y7fs53Pd+t3jzNeku8
         mgmmO0+DTbyGT2o8u2EAO832jz20nhs9V/CiPL6vJLyX7bK7MjkUvG+/qrvORSY8
         Qj3UPAt4aDyRBui7eu3nvHSHCjwUKPs8xgqrPGMhgTwj0pg82KxVPfzqZbuVyQe7
         O88oPUAMADsgdoO7hx2LPDZ9RzyMLkI634P+u1HFcDzmgoo8CfX7PEyUfj1nTAU9
         NiOBvGlyDbxs+uc7o331PAQJEjy1Qz48ZiuguxfG1zxFDAQ7vGURuwPOLTsNlNs8
         1xgSPaAhjj0SPiw9ivilvM9Fa7z4aaQ88CbJPFN5kTpKwJ0883CFu0QVBD1QbAm7
         Li//OwInnrtbmJw8I6j9PIHkjzzsmfS71J6du9sBB7ytMu47UKmGPFU4Az2Xcew8
         Rlzcuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgsmCIOxQPGLzej8078rgpPeVyxTzzt247
         P3KOu0eZBDwzpXi7I+dCPDw4Zjs+ubw8ytqsPEpfCzwLWuk6zvNAO8xtQrt5MKw7
         kVMYug/cCrwypRW86VXRvCGbRzxvhnk8oLvfPGMhgTyzBWM9EqZuu/zqZbuVyQe7
         /zs0PGJTozuE75y8HBSdPLeYaDx2ewe66swIO0D7EjvgAjQ87ROnPPJRHz1uzs48
         i1NSvK3Syjtkxkg7SGRgPAQJEjxMC5M85+rZu1Ppnzzcgy26zu84vLuVITwQ6VM8
         zE2cPDs+Az0RSNg8mmaYvKD5bDy/+Vs8dwolPKP6Ybqg4aw8RaQZPDStmDyqOMG6
         0UwXulJZortqFgg8MnZCPPMdm7u5CUi7O7PsOWaOF7pU6986kh0VPC58njzNdqw8
         VgMdPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/aHUO3RtI7ykJ6Q76BQbPd+t3jxcMhS8
         YDi5OhdfETx1BAu7Yj9BPJp5TTqR+oE8z7m7PDxGYbvX3mq86zwcvDKWyLvFfo07
         hWuvu+ubhLuJIcE8eu3nvPjvEjtszoo8oLvfPGMhgTxZBss8d8LGPOub5juVyQe7
         uipMPXD79TtgpAW7/kKwPN9nlTy/slY6w9mAOiyqzDrGoIw8eHoBPTyVoT0UJTE9
         A3yZvBzVOryGK408MF3wPLNgbLue29M77+wRPFMg1jxCUMk7ulUZvJwKhzx6UmU8
         kBTGPAVhQz2YAuo8WuFyvGs5d7wMOdg8JEaVPNJKhTvub188i15vPBlPrTwEkJo4
         vN4FPI4heTxTKeQ8RMgXPd16xDxZbgW5YjvqOxZJmbwXBsw8SAvYurLY8DvpZ3k7
         sTvnPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVsZqOvnKKLxqiSY8df4MvMArILyiwBk8
         E6wzPR1qxjtAcBm8HrokvKquSLyQ3Se8Hr5PvNQYVzpnOKI85BjYO7laB7xDdMe7
         biWbOHkGVLrJwZy7/+dVPAl/ErzEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grx5pxO8IeoqvAY4BL2Z+zU9gJvWO9GxTLxGLWm838B9vPzaP7wxJ2C8
         7mVqPFKQKDo9Aku8UT0lvLNgbLtlimy8Y+FLvG0ObrwPLj09s8gFPEUFYrz6tKi8
         J4yevFJ0fLx8gpS8WHGkPJpB1ruVOQq88WFKvKd6nbtqs6W8b1n4vKoUybwdnhA9
         rXCxO0oIRLyXyVC8/ZI9vISpK7x8Rai70UM+PR+h9DsS+SO8/5WBvKKUmrzEkyG8
         LaLlvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgeEKDu2opVLox9ow7wmdfPeqRCD00X9E7
         feMWOybHMbzOslU7wJq9PBy5rTxZNh89UqXxPPWnVruKp5e6aMxmOrL2ATyOCxw5
         kx+xugffojiPurG64lEGvT7hoDwL8LQ8Ny9FPAdEQDx+0TA9EqZuuzGcST1212g9
         u0eSPWthpzu43Z68YouuPN9nlTzDCm651EiSvG4njDxSpSE8iQagPAFt0jzJiBY8
         VaIQOwLj9TrAnic7aO3yPAQJEjxcsbo8s8+LuwF1WzxpBzU853mgvL9tgjxFnP47
         AJ9QPHEKNTyhkwU83xvFu6Hb2btDMuY8WzgxPKF+wbk8GUs85kmaPBmwKzwn08g7
         Guugu0mlPbtvceA8uIDEPNTuGjxlyLo7fTIIPNzVFL37mC097H8fvOYMQ7v6HzG7
         MdOqPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgbo8RPTQWu7wWls67df4MvMArILyiwBk8
         QoVGvPhP3zxfXvq5K0AyvMcOAbyeARC8T22GvJsoxDzkjYc78egSvLnoRLw4Mb+7
         zuBCvK/Fijsxati7N5xKPNI2O7xbsw+8h3oevLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzIrow8xzmGvP8BhLzuWGu8b77gPG6UNLsWB3u8MKCfvPzaP7wxJ2C8
         7mVqPND3QjwL0Ai8HJsLvLNgbLtlimy8wIzyu/X3orwqRIu8ZXcWPeFotjo4bJm8
         hESwvFYvUrz/BH6825eEPOFdmTvqfBq8FnYpu6d6nbtFrY68BdR4vC0xzbz0YmK8
         awr8PNolcTuIc4W87RbGvPMdm7v03Lm8h9t0vLRo5jy9cWi7jRF7vMGNsrxG6wa8
         Ju2FvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgus+hPDdsqrxqOKc7df4MvMArILyiwBk8
         heRdvHhcoDzcg7C7glbwu+MbfDv4Zdk5NgNsu4vwfrrq1FK8buFEvBoJUrz6J0e8
         4Hd5OiAunD241hy8nD4pOs4AgzqYzfq6pnIcO+ltj7vb+r+7EqZuu/zqZbuVyQe7
         ykf/uhS8GrwZsUw8ROSauvbMRbxEQ3C8+f7TPDglfLv1fl684TaGvPzaP7wxJ2C8
         7mVqPFRPKTya0GC8OloBvLNgbLtlimy8Kvw6u6l/c7xhZou8BWQXPbYeuDrx6pu8
         IBS3vLjsVryOCHu8JBJ2PNvIpDu5Nku8xkyau6d6nbtbemu8aD9OvFSnyLwcIG+8
         WsbUPO4xkrlbj2+8flSTvCeFFbw4jVW6xNZnvL4YBD2kWoy6E6OEvBE55Lyq6Ca8
         ltXzvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/rCFPE1Pbbw4erA6df4MvMArILyiwBk8
         cWQZu78SnDwtEBS6RssAu2G0F7yafYe7ID/WOqnw+Ls2AiC8lVwWuqEXtjti2Ue8
         C1W/u3lb8bvkYeM8hdUGPLaST7xbsw+8NgPWuqhs0bvXptE7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwKeL46zgCdO0kehjs//bS7OSqkPMobjLvWWcQ7p8AcPCdTD7o2oPc6
         n7JOO2nBmbuPOB27X85Ru7NgbLuVnSY735Vxu7baNTySffK7DgC1PAIPlzmkUU07
         OkUePIlnrTobFJ87CeNvuzbKdbu4uj27vSekOad6nbvHXE88k74KOogcNDwfB+27
         fiCbPLNwwrpWSds7zzA2PJTB/rtAOog8bVW5uwKSiDwnk1S7OmzHOyweGDyrqUS6
         +wSouw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2NIiPN0Gw7vXyRG7L8zKPOVyxTwPLZi8
         LZu2u8nxjjvgP0A7qtrJO6I+DD1cmaW6qOB7PO7nFLozJZa8gM43vKf4GbyS28g7
         83pGPYMzjbuNOoS7KWKQvCGbRzwGcF08I4aDPHKgsjzb+r+7EqZuu/zqZbuVyQe7
         gOAQPJLcRzyDXm85TUdzPB7ahDxwDgm8AFrUOyjFozpVx2I6TiUQPOBPBjwkOm48
         It4jvHPxHTyG1Ne7wzwJPLNgbLux8Ko8getju2rjHDxTxBK8RCZaO5gElDtwBgE7
         NGw5PGB6EDwZtGE8jtgWvKmtXLltC448MfNPO6d6nbsJ/ko8XON6PNxtOTw4d2i8
         N3I/vOoRxjsAq6q75ZbzO4ZchDrsmK465bW2upatGDzHw0Y6xnv8OzHYcjx0Uw48
         wjpyPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAggD16O8UbGbwud9k7BjyQPOVyxTwuTxq8
         XN1WvIy77DtdE6W7ONCpO39LETyD4Ps6gDxtPIPmuTwS23q8Rm7Du/84SjtabBS8
         GYuauxDieLz80WI7LMBAvHi9wroqplM7u1HmPNKLujvaX405EqZuu/zqZbuVyQe7
         dfsJvOtIlDwwI3A75seCPN9nlTxzygu8QJy5O5LNHzqu5Aw7VQpiPDBrsjyU1cY8
         M2KGvKFKyzvH8q88B3DPu7NgbLuPIpw8faVpPKvTSTzGYDy8+expO+j3aDpxzp87
         c3A9PH9uazyNc3Y8pITUu3jNhzts2j88grN7u6d6nbsj/Pc7T6E5PDxNUzyrgn68
         zp4evFCVvDt4hRe8/WCaOykeMrr+1Gs8vQLYuqQjFTwXhtm7eJ0COxWKnDvEkyG8
         n5g8PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgS+MXPBpOQrwWXZc7uP6ZPOqDczyQdyq8
         6+2tO13LgDzXx6C6bIoOPX0Jgzzrm6g6SuWwPCmMgjtN+em7+BUjuxXcSj3jt7W7
         09RVvJGcpbw+5j28sWJ7u+7aJrx0wG27o4dfPGMhgTzXptE7EqZuu/zqZbuVyQe7
         dfsJvFg3Hzz/SxM7q9vEPGKDtjzDvge6TauKPPgambqJk9s8IktvPI6zpDwA0so8
         uWKXvMTyEzyDkiO8q3oGvLNgbLt9+ss8DkloO3u3hzzeqCS8bUycPDjsjLkZtxU8
         T2nJO/C5QzymQ4E8eodXvBjjaDzDtsE7spL4u6d6nbvWK3w8MocmPBodEDz0IDu8
         zKa+PCG5uDrWtio776+WO6xmx7vKMFQ6l1oOPCnZ3DtxP5O7pPisPDNfbjzGipi7
         OI6LPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgIsMOPRlgs7zcFdy7df4MvMArILyiwBk8
         5EowvCXL5jw9WGc6ZF4vvIDFL7wQe1S8nnmmvL+Rh7uX3CE8OBeIuDipA7yMYY67
         B8fwu5QkoDw4nn86rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwkWWi8GYHBvLeYaDxFuU68PfLePJ1tqTnZ5lO8ZLGCvLdrJLzKQ0C8
         qLsMPHVnfTvuUFC7q3oGvLNgbLuaiSi8csg0vIc/e7w6pXm839I1PMkzVTvy75W7
         oUuMuoGCpbtBRrm7ZMKHOzPdtTtBrio8lzwCvKd6nbt5aZO7u6rquCqABTs6kVK8
         +GSBuiNxBDykE8m79pUzOiEwprvDvrU7FXVevBL27jylZl67jrA0vLE1arwSlRG8
         pxaSvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgFFKYPFR3YbxDRLS6pqN7u1KwJjs+P9K8
         3XxbvI/gUjwTURm7cYNcuzA7JTzsrpO7fTbrOwECsDxlJ3+7slabu/YjPrwPMnE7
         pyY2vNFTMbzTxLy69PL5u4GO07u9LNo7/Ta4POltj7vb+r+7EqZuu/zqZbuVyQe7
         ykf/uvD3Oj1agsG83dQWPKH1pTyBSO+7yWeOPJNGaLv5+uY7ObQbPKfy4TvJiBY8
         0EkTvEdyKzzODB89kHP4u7NgbLtv1bI85sQaO0U5VTzksRy8DQmCPLFXdjoQzAI8
         LyJaO/KbtbkXurg64frlufn9KjzP/wg9DvMKvKd6nbugbq07fUHVO3nI3DvIw2a8
         VICmPER7gTpBgya8qzOpu6xmx7vwfIC6Vt3mOgDCWTv8hse7Z1AGPHiX9DtChOi7
         qGlNPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgmoIMuy8MGbzVoEA8df4MvMArILyiwBk8
         IU+yOsmbaDvC/w28T34uvAxhPbxwwhe8SgNDvAd6N7w5B9a79MgzOxLWmDz2Yaw8
         Ibn4uHxkA7xv3Dm8rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwLQxI8iC0vvGKDtjxlD4I7cQ4JvOTyLzze3LA73KTzO68VNzwVlwY8
         uT8Au2nlybt/HUY9xZSaOrNgbLtxgJU7AJaNPO7X9DuFyNY7YpuyugcJhDuDWv88
         oMSEPLkJFjxsznE8SRUMvJpOmDttgik9XKCYu6d6nbtUX3E8eIS+PCoylzw2y4M8
         nzkWu7P8+brkEaA9sbg2PVubBDtfVKk7KUWqO8d5tLyUA9A8sOstu0/KVbtlSuK6
         Q6fjPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCwwlO50+DLkGjQS7u1crPOVyxTybSQe9
         U4cePA7ce7xXdlo8CM7TPLz+Gz3FliM8NQbLPOkedLxaaKK8YfhmvBZWVbwlmKg9
         NKuGO0VJorzxmVK8rMypvIGO07vILAk8bVtSPGNmhz3b+r+7EqZuu/zqZbuVyQe7
         +ovnPIfn6Dxwz8k8t1G2PP8BhLzUjk08A6bevLkVrTx8qa47NFYvPKZmtbpnmZU7
         nfSXvJxNcbxqBkQ9URwEPLNgbLtvlV88wSFePM9cFzx8FB48mbbivNH4qTwpNhs8
         SwI0PCisNjwgmBs8W+cyvBZlbTu1o5E577OwOqd6nbuEasI7Xo6yu8LiKDxdSXI8
         yBuPus49MjwuAX68XMFsvOBbI7z7S+m8g8yGOxU3kr3YFRs9VooEPGfyjDxbqBM8
         baduug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCE4iPKdyKby2YiE73XAMPdlCVD3pR5m8
         Dj/aujgmOTxTGcO6N6YMPZtgmjxuaJE8ievUPEAWBLtswKC8SvMUvJcuUbwFhm+8
         56csPQySBT119pm6LzfDvEyEDT29LNo7u1HmPKhEHzzb+r+7EqZuu/zqZbuVyQe7
         ykf/unlbrTy7SC88gETSPDZ9RzwyG/86OJ0CPNYuOzs8jos8mB+HPK6dWDzg47Y8
         phy7vAEZ2DlWaxU8kHP4u7NgbLs4ReQ8u+QVPPGHlzw2Irg6V7lNOkZWSzxht4c8
         Nw+ePF8+kTxlV408ZiVkvIysHjws+1C8uT8sO6d6nbtFF0E8LRzVOxm+qTyaJh68
         TlcKPMGZvTtWIVc8H9lxPNl40rsKoPM7cXmBPFptOjtGBoE7mzLIOSpiGTssQAy8
         u+lnOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgpW4LOx9367rgvaM4gWJSPOo3rDxNsgC9
         8IfhuhYCsLvm9W47qdEFPZ5g4DsMaOG64A6pPDrmX7ySNpW8H6VQvBzOQ7zDSmw9
         7Z3YPEv+dbwCgDe83mwKu07OMruYzfq6mIPPOiIgwzzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu3lbrTy0LLo8BCq7PB7ahDyRNw47fIejuzHthDtXueo8hLu8PLw5pjxuzs48
         S1/MvGtRabsYNM67qvPJubNgbLtfFJs8n+qBPD3hvTwuQBQ8YZhluxeX6zv+LOU8
         LPbBPBFdnDxqE7g88H2RvJIGD7y0JNk7MfNPO6d6nbsqaJc8zrrPPCfuyzxQ3Qm7
         ofn3u7RsDjz8HOQ82/XVPMO6hDsKloc8B30UPIjIhjsB8j+7HwddPOjUnjyTc0a7
         eYl7PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgNXelu2WmSDxZ2g28R215PNro9zx9DgK9
         CKQXPJ97Hb2ses88hiKEPMajfz3YT9889lO0PAfUebz4GKa8LscvvOPHxDxeFGU9
         Q8L0u1QUpLwiAlS8RbyKvPjvEjsqplM71+fsPCUacTvb+r+7EqZuu/zqZbuVyQe7
         /dSgPAD71zzLWcY8O9OgPPbMRbzSQic81BIPvWe2yzw+qzU88ZyBPH2YjDsvbDY8
         qleqvPJBZrwnMY88+d4iPLNgbLvvpoM8Q7j7O0/4azx++OI7ZdQEvaawuDyS6Co8
         e1xRPDHLKztKK5U7SkgLu+eNZbye3OI6mMqctqd6nbudJwo856cevGOgVTwrcXc8
         efQHOk4rLDyCcui7d0vZu4SpK7waj6S8Fs6ROdhzfr3IwgI9UNnXO5RMiTy6//E7
         raV0vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgL2ABO7cJIrwiLhA8GoStPOo3rDwRqmY7
         veoWPGbz9jty+6a7H6OXPYe3STuX1cs8OsYNPbZ5mbujV5W8VskOvPEdFj3fIKE7
         JtD+u08eh7zkC3g7KWKQvIpfZDvILAk8M2PFPGdDYTzXptE7EqZuu+ub5juVyQe7
         /zs0PA5PTjzDYhG8+8oGPbBhJjwCxjo6n75fO6IqzjoPlyQ95gvgPEXc7Ty/9aI8
         gP+uu3jaNLsLcFa7WdSJPLNgbLvjqgs8AiVeO5hF2zy1rwi7n6bMOjrUNTwGIAw9
         FzgNPcLdJz0Xq+Q8JF1+vHkzUDrz9iW8uUKtPPz3STvnqZ881WwxuiFvBD0JvVS8
         Y9p7PPd3Pjw10fa6jUcMPH8Zs7ngHIC5BcsmO9Ext7tsWcw7RgvjPLoyDz1IcPw8
         8aiYuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgOxkbPMiNErxt7rE68KmFPWgvFT23Va+7
         y4QKPMQbFDyeFp47PMvnPGHgRDySRMw8AsoHPfR1aTvrn0G8GkzZu2oZHjtOFcq7
         c/YJO0fEHjs1BPQ7V48ivS8Pqzx1BtE8ZhcUPflOGz0dRLA9d8LGPPzqZbuVyQe7
         /zs0PLeNfjukVkW8/gDRPLeYaDzcPTo7Eoq/u6RZCTyUoNs8is4IPXtWbz2eSgc9
         MDVDvMFZTzyNu2q8+MztPBuVrzwTRDg8Lnxluypp4zy3rn46dnGUuxZk5jtn+wo9
         wnIKPfzARD1Lwhw91aG9vIw3uDpxdya7kXeyPKaZpTtIBeQ8/RofPKg1Aj0jIr26
         yJk1O23GiDsVVjY9kZL5PDu7nTxseIU7Q9E/ukGmartQl287bnNPPLOrzDwJHO88
         bC85uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCY0sO+GsJrwv0ws8df4MvMArILyiwBk8
         RD/UPOW36Dukgqu7qpH7u9dJLrwhIxO8Hw0LOyroJbwPbJi7KYTXu4amGD1ezIQ8
         joIRvEQqULxtES28WeTJO7jWqrtbsw+8yENMOrS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxpHLs8dvmZO6H1pTwVfIw8RKNOO8BHhzunoqs7s0x8PNa00jtM4Lo8
         3ZWovPzF1DvTBI48jbsQvLNgbLvzJu08y8XpPPb9izwSTOE7IrMNuzA7Mzz9p9Y8
         karMPJBiazzklrY8ehiWvIsQDTzsUG48tTIQO6d6nbudL9U8rI+hPJbt1jz1Zlg8
         kHtpPJlxx7s+Cfw8AyDGPMQLkLscn3g3cZH6O4RE5bx3ZBI9vOrau6lG2zvzgvi7
         05MEPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAglvdOu31yDbyCmEI8HPG+uhREuDsDMwS9
         HtbWO3qXoTrfnhC8JAMPu+vIKrw92Ai8/yk8Og8AAD0U2Mw8fLc2vOcVN7wwf2i8
         6tlDvN43brymXQ683rgoPO7aJrxbsw+8Kv9FvNKLujvaX405EqZuu/zqZbuVyQe7
         dfsJvBxcFT0PysE8RQQQPLeYaDyvnBY7/qSoOwrf2jkQuW48UUaLPIv/1jzg47Y8
         cvuUvAd9MzzCfEi8rvCrO7NgbLtpS5s8BOAFPDlDkTwCdAc6Puz2u19EEjxqKJM8
         9++JPAYcyzzE5sA8y/RnvK8+kTzi3Lc7IrStO6F+wbkwXJw8JN8YPA5CkDxTWnS7
         7J/tuiSLlLih/CY8Vw04POLpBLwOxpw8A0IaPMoKAjqsmWU6oz5cPCN0gzwMy7k8
         3+6Cuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgDyi2u4A0Rrvp3gI89dbxPO/8kjwi4V28
         p6N0uzLbnrtVZDa7s+tNPGSGIT3o4MM81GSiPHjf2btyeEW8iLXzu/LkJLy+SSu8
         IxgQu3zncDxDo948LzfDvMF+/Dxszoo8GM2+PAdEQDzZO008EqZuu/zqZbuVyQe7
         8IiGu4A/xjs3deg7Jb+iPLeYaDx3KQg5bmxgvGo+nTsblmw8yHCxPGiZAT1uzs48
         LleVvPXDW7yJQlk8dCJjOrNgbLvkHnE8uY2NuvTCtzzzMLa5TXTlux9DujtYUas8
         Jc/pPF6ROz1/PB89lk/ZvFQ4WLzSveI86QVFPKd6nbt/E8k8F8fxO7Sy6Dz3pXW6
         ekp5vMqgDjxPcKg870DpPCOktjwlIBK8wBJ4t4St2jsHNRK8xoBKPCj50zzFGnG7
         hmATPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCW8HO7EG8LsFjcQ7VT49Pdro9zzd/V27
         TRoYOyQoAzuI3ce6ZVhtOxSRabsQxSo8mJmXPGAZsTz7COS7JHgzvGcwwLuO/YU6
         RNAXu59eSbwAhQ27IQrGvLjWqrt1BtE8GM2+PCUacTvaX405EqZuu/zqZbvEFe09
         OYZvPWazyDvFDwW8PepzPN9nlTxjNTY7/bPwOjYbbDvL3IE7wCNYPGiZAT35uOY8
         CvQxvCDL4Dv91QU8a9vbPBuVrzxQMEc8PpXTu8TwEzzB6rw6hcB7vPlokTzaLGQ8
         t7SGPKsX0TyQ6Kk8b1UdvIkpNjxXl3A8BqYfPKF+wbnf9GQ8el47PFMfdDwvEim6
         3SIbPMfDxTvWQBc8jqeFPALlYjyCI2+6NcjsO6cO3rwKTQA9ENzhu9rzQjvuVec7
         rDiQPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7V29OXoe7rsnjvI7ppn7PNro9zyYx5q8
         XimiOyjN5zm6cj+7w/e8OvRULzzmRaw8Nql2PANLWbxV9om8K68rvOowJj0ta8I8
         pFI/vAoQg7zIkUG7N4+NvLjWqruYzfq6t9knPeltj7vXptE7EqZuu/zqZbuVyQe7
         fZdXPKbWSDxnVKw7IaYvPKH1pTyDFxw7q7fNubnEETvXtAU8pT6UPH6CGz1M4Lo8
         A0I9vI3eiLwTsgw9a/8nPLNgbLtgDSA7f3uTPFARgjzLDbo6k3xvvMMznjwnuFk8
         9W7KPBAgKD2kv+E8jkiWvPQhh7zsagI9iIdIPMyBNzuZhmA8/2dwPDdLsjxt5767
         TYrHO/E9DTw8Jq889D8PPYFWrjylb6e7+GTeO1Mmr7wWVfA8jnGGu5peFjplSuK6
         49oFPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQf2fOpxMJ7zoXyA8df4MvMArILyiwBk8
         6XY4PSbcwzty2Qa8FwIzvMXUQbxzyyu8hTd5vCifprtfy3s8caVHuUgOZ7tjH8K6
         Zj3qOrwJkjuAOEK75I1bPNI2O7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GryYsKK8IhmQvLIdWDjqEDw9/eDeOzm7Jrwcvle8rZozvPzaP7wxJ2C8
         7mVqPInJR7wiyFk8jbsQvLNgbLtlimy8824Zu5c8Lrzeghw9/B9BO4Gqc7zk1uC7
         2ugBu9GsoLuz/Qe8XfcUPKbKhLyudGg8mZ7uuvu5ObtkuDK8lNwlu45GvrpltxQ9
         57KwO7qIJ7wFiju829LQu/hyCrwbreQ70zIUPRilg7r5qSq81bWHO3BDOzyLTz48
         GLuOPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgJR+1PD+yJ7zkWgW89UwEPOqDczwRbfa8
         PZlIvCl+MzxhfeO5BsvNNw6E/rv0Qam7UNUEPP96NjzftgC60S29uvn8E7yWGkK8
         Us3Pu3mRMrwop248haNivB9X7Dtvhnk8dUiXPCUacTvb+r+7EqZuu/zqZbuVyQe7
         BlOUO1iFtDx4USU8vHUdPDZ9RzxuBG27yM1RPM+S37qn7Ow8QcLGPJV4Tzws8qY8
         PR64vLxgwTpudIs6626XO7NgbLuZ7bw82t21O03RxTxzCYE8cOQCOw7ztbt4k6U8
         T+CMPKNMiDw+BT88mfTru3rL9LtJdW88+CMZPKP6YbpHEfg7JREuPAzmhjyk/Jg8
         7FLPOwhwmLwDltk85oZ+PIxJe7bQOgo8qZuFOsjdcDy/oy873GK3PAxX2DzApTM8
         irdoOg==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgByWyOzYfdbtiPzi6G0lkPdro9zyhX4K6
         0FYpPNLjwbtp5S08UsLDPGC+tzwIKAY9BasBPZCeELwzti67HalquuQutzv0bfG7
         a20nubC3rjw3w+Q6OzUovSE9tTwOsCA9dUiXPIAOND0CKpc97CMLPgRqHj2VyQe7
         +ovnPHY9ejsoyI+8tfDSPDZ9RzwFJFc8loDtu5ET6zsKRgU9qFIUPeBihT2HOhk9
         9Mt4vAwF6bpPMW28FYzjPAQJEjwXvhk8vPSau75u/DwIjWA8e5I1vDvkKTuhg588
         4q7FPIr6Cj0cA5Y8d0IVvCbUM7z5NkQ8+oyZPKP6YbqnUDY8IKINPKiPsjwIu5A8
         MSgevFuLDDqkwtM84gD0PDqf2jwCsgc8HygbPGm3orvlWfM5hpolPQv8KD3ZdMQ8
         0RDSOQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCutePNjedLzbmYg7u1crPOXMIT1D0Ai9
         eMlNu8TLmjylxmu7bGfiOxq1obtpidg7qZ35O5GLvTp3qpC8CrlRvMRya7zLXHS8
         3vUXvCEferxrhVU93mwKu0pG/Lt0wG27kN6dPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj2rGso8PUNRPCtGBTzCHF67odazPDfX3bp0Ehy6pzBpO4DLJDx5AJc8
         19TFvPpRmbuQ7dc7B3DPu7NgbLskF/083MIDPDXpxDs2Swa82CinPJvkerlMpLM7
         uENNPBQrKDxY9Hw89x9HvGW+NLonrMi7gNwsu6d6nbtOhcQ88osgO43oaTymLam7
         MjWqPGuVGjrVOqA7asD6O5TB/ruOuvW7Vk+qu8Kzljwb3nK7m34LO5TBJDzEkyG8
         Hv8hPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgR3MbO5sGebzp5mY86BQbPeo3rDwc4XW8
         cYECvO+Jczwmuzm8PMf/O+pAkbtxPz48XTyVPA5zFbx0V5y8nKAwvBGvL7x2Vja8
         kNQ7vGkyZ7x+9249lkfivKvyfrkyQyU85ExwPVXeGruPOv08EqZuu/zqZbuVyQe7
         8IiGuy1omTshRVw8pe6WPDZ9RzwnkVy7X2qqPMs+zrpdMqc5k3elO8/WQztOels7
         E7sAOzSs67tF7sc5/FRIO7NgbLusj/s7Huuru+XEyTuizcy6zV6IPK5jyLo6KXc8
         33eRPGmjmzzxTqw8QK+SvCj4WLwwa5M7Ff6lOqP6YbpPv6I84DA7PHUbjjwdOa27
         omWpPIem8znMti8702sFPKxmx7sL1wQ8GvmuuygyqDw7kLC7eR3tO5VrNjwn2e27
         7Azxuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgesR6PEcccbzqfiE7df4MvMArILyiwBk8
         RFwRuwz/nzxjw/K68iFrOzk10rtVKcs6bJFEOz1DG7w33mG8w94zvC4kZTsLk4a6
         oGqqOf1cn7sJ7tE8b86BOkpG/LvhOee7XX4QPOltj7vZO008EqZuu/zqZbuVyQe7
         7T/NuxS8Grx0QBK8Jxi0O7eYaDzTgKO7E+qdPGzBd7uj0e87r4VFPL2xhDx5AJc8
         OSxwvAl6M7yZMgm8EkkUuwQJEjy725A8yRw2O2RPYDwIsGu6sJHQO4UQpzuICEI8
         aR6FPJFWbDwE2mw8W1pHvP3hfbyopIQ8NiY4O6P6YbqeUWc898+APKgVgTxnxXa7
         HEeGPJXfJLsc5sY8y6KjPFo9G7sM+588P8tXu+RGozx3/I67iGoGPNbNhDwriLi7
         SLZOPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgwgFzOoWW7ToITDK7u1crPOqDczy3Tk68
         0iQovKftLbvtfrQ6Yfa3O4400zzl+oY6arQ8PDW+p7vfMVK8Js8evOhmnLs/VwM8
         hngLPSRTHrwY2Dg7EGZGvCE9tTxszoo8pnIcO9KLujvb+r+7EqZuu/zqZbuVyQe7
         BArbO+tIlDzyrvS7rpQ4PB7ahDxRrxm8aIZ3O+CKRzpziH07W9gqPFKBEjws8qY8
         uQGSvLR8Kzyh7Rq84LbzO7NgbLt6Xf88g0lHuCfELjyHJNm7CIprOza+CjyTAlY7
         gVdKPMEBATywv1w8a8RbvJN1UjxtwIg8HLjiuqd6nbuhyEk8HXa6PFWmSDxli0+8
         PSAsvIPt4DvVEN443I0gPCkeMrqfD847UkMMuhav+zozivg7eKvdO7vSZjxkzBu7
         HKpsPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgJmkOu/TsGLw76EA8L8zKPOo3rDzyM1O8
         IxyAPCoQTzskTfy7aNGCPSWSID2KNCc9DZsIPREWd7wgk6W8SeM3vGQvnTy/Bog8
         aNUhPajLO7yIZeu79AtMvKvyfrlL0lC5k6odPDCORD3XptE7EqZuu/zqZbuVyQe7
         YaFcOSagJzzhymE81mIJPR7ahDypArC5BJmkuoAagDss/jY9Hfb7PCEUED0fwN48
         PMytvL1a6Lsu00S8Ju2CO7NgbLt5/Uw8nBxtPL7a8Dy/opg7IvGJvNCccTx5DJ48
         TTijPGDQnTxBrZE8JMdpvD9nmbwznLk8jJN8O6P6YboBAXY8Rf2iPNtjmTx6rEK6
         qAMTvDe5Fzu2HiA9/iPbPIqgsbrYD3Q8yoKIO4//UrxeysE8AI7ROwoWSzyIWMc7
         bXtKPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgOieuOkZ3KLxXFyA8df4MvMArILyiwBk8
         Gbs2PR7nzzv8rge8c/QzvC96LLxXVSy8jXd3vF9mn7tkG/Y7gx2mOhSCYru5ziS7
         Bb49O7+KJjzBTiO7yDNhPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8Gryt8be8oQCtvMCPlLyirz49g7HlO5tiDrzcKIS8OB2UvPzaP7wxJ2C8
         7mVqPHRVyLvehBi7UT0lvLNgbLtlimy8it/4vGgO07yjnCE9RS4yPJPCXbwDvAy8
         ab9RvBAWPrxLuz+8EoAsPIyWTLxMS9K6PEA8vKd6nbspjz+8gpaTvN18eLyHThc9
         wGLLO3dgBby5Imq8Fd5hvCeFFbzJ+Ve8UFZAPavn+jtLix68GmgnvL6kV7zePhy8
         5ZW5vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgdog/PEnScLym9LU7gWJSPGgvFT1YTAi9
         //cdu2iTqTx1fGe7mr9RPcw/8TzF/i88Ce32PGQvV7xx+4O8n2URPhyWZrzaU4e8
         7ANpvF/Wp7wp9Um8mygqvIpfZDsGmcY6mUKdO/lOGz3aX405d8LGPPzqZbuVyQe7
         ETgbOxxcFT3Mbss8LucCPXOxJLxYQxw8Pb+xPP1ke7tKvPQ8iZEPPLg5XDu8Vk48
         tMm1vDakWbwYhY+8B3DPu7NgbLsBC5M8wkF+PA8EDjyBk1g87IrBPLrla7tyHgU7
         0g8HvJq52buQS4C7zsRsutEh/bujZ4e8GKgpvKd6nbti1Fg5iygUvATfGrw78Q89
         Otj2O7H0mbtXpbA7giamuyeFFbxq+RO8Ij5PvJWR+jwsRxy79vYHvNPkLbxaL+O7
         rehSuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+L4VPYkyuLztofe7df4MvMArILyiwBk8
         PHZDvBjB2zyV5uk5C+s8vAsgMrykBke8Rf6tvCMEj7pcm/w7zmDiuzbaxLsFJxq7
         P2Zqu6xZkDyiz626rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwSg1C8JwK6vNn0xLt4NmW8AyjpPKWI3roe+n68neSsvPzaP7wxJ2C8
         7mVqPIUYYbtRL/Q7UT0lvLNgbLtlimy8GfQ0vEMXwLz2XIm8pfEWPcvLrzo8Qpy8
         4wzBvGKtWLyv/nS8XK9kPMOY/LtO07s5c3s+vKd6nbuLuGe8qPSYvO+s0bynB168
         05L8PKQ0VzvjKoO8vH3TvFWXILwBjpC8I3xnvF40/zzEao66Mp2FvOuV0ryq6Ca8
         bae6vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfZcOPX9CtLyeKNe7df4MvMArILyiwBk8
         JCw1vCOw4jyFbSg6IU0xvK5dOrzOx0K8Me+OvOwjd7vsec46fP4TvGnT57sMQ7m7
         bvL7uwUgtjtAgZs8pgQ0PAl/ErzhOee7h3oevKhs0bvb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzsBqA8tkZHvNn0xLu3cSG8tK/oPMEdXrloit67IjskvPzaP7wxJ2C8
         7mVqPHcpKLyRHSy8b/wavLNgbLtlimy8ECxiPJbY/rtzKzi82FsEPWQvCbqoSXa7
         tP01vFa2Qby+HD+8mXcxPKEiTrzI1x27YS81vKd6nbs28iy8V0fuO/JPDrxZhGQ5
         LeShPLi3gbucKuk8PI0YPCeFFbxpsYw85BE+vGFU8Dz8SwG7gcXbu/eJJbzePhy8
         ynQ6PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgFw9XO35aKrxamAY8fQnBPNlCVD3EBwi9
         qSbfPKIMHTxzXX679O2DPeeB4jyirDM8qGoMPXo+fbyS2me8CCMUPm6fYbzwVYq8
         5uppvOfapbwlYku89AtMvCGbRzwyQyU8FIqEu7hNXT3b+r+7d8LGPPzqZbuVyQe7
         ykf/ulF3AD1uWMw8bEIIPdK9gruqyac8BbmFPONim7vtKts8MuwlPH2YjDsMBJM8
         QYqYvPKAdLx5emW8HJsLvLNgbLvuoQM9Td+7PLmaSzz3S5U8VxKNPG9ETLuoOHc7
         xXeduzcO0Lv4P4W7tJYeOob8lbuKO5a8d64mvKd6nbvWq9Y5sN7Uu4KSwrv6rRs9
         OuLUO7i/prsI5MW7+RQkvD4OG7xrGpm8SkgXvOvT2zz69AO7l8J1O/Y53rrzgvi7
         zAyMOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgwinFPEQIjrz5rxW7df4MvMArILyiwBk8
         lorDuwDIyTzs1kg6vt92OwqHhbsp5hm8kaRZOoaPaLxIMVm8kJs0vOCAT7xfBl28
         5ZNBvJkY1rvIWHU9LAxfO0pG/Lt0wG27BkNZutKLujvb+r+7EqZuu/zqZbuVyQe7
         8IiGuxS8GryaFMI8WgKiO48NAbvWpyi8QoPmPGuhzLkjO3m7liXQu/zaP7wxJ2C8
         7mVqPIfSWLx5Jma64RwgvLNgbLtlimy8RQ2HPCOKDLvaSHi8VZHGPEva3TpQM6G7
         zKuguzSbYLxLbXy8jdSKPCXvVrxIQpS7NzYFvKd6nbvFtYm8BTT/O4Y4PbtMcBi8
         qNXYPNpXMDsHpRS7ydN7u5vAErwhaMk8h95wvN/FITxVPRm69/dFu48CjjsUjIi7
         ESU9PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgR3rUPDRhYbxdEPy7Go4tu1KwJjvJKAG9
         UvUzvDw5kzxWB746KJZpu02M3Tyvboq7QCOSuYCjlboCyHS8jGFQvHzCabzOd127
         dHK/PEpY6jtj9l48tMCdOY7nmjsqplM7NgPWuk452jrb+r+7EqZuu/zqZbuVyQe7
         dfsJvIzWDT0q/II7iadiOytGBTwwj068C29sO34MXDvGDIu7xla/Oyxc9TpaZ807
         yBaDvHeQ6zrEAhS8JVBmu7NgbLtCsoQ8fSaFO8XK7TsTyYG8rcXLO+7SnzucMfi7
         E3pLulr4BryE5hG8bQzOO1WCyjrQK0a8aGLTu6d6nbvI6dS7M4BAuqcBBjtZ7Vi8
         OD+CPPHVXjsQYdS7/HwAu6xmx7tmaRc8ugBCvOJSjztNQoU73hPju+NebrmQtt65
         KSwCvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgBAteujYB67t9owg8df4MvMArILyiwBk8
         imy9u53rJjs9N6K7sCHwu/PvB7xr+Rq8qboGvCX3Lz1ytFa7TWX5u3/vLbwX61G8
         +hMMvBS8Z7yAzC+8TiESPNI2O7x0wG27FIqEu7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grx5fsE8tsBKukri97wIFAi809GXO8Bg3bvOzNO7Jsa9u4ohErxFCPG7
         rPHlO35WAz3ivIO8/tsVvLNgbLt/3s+7dER9PFq/iLtI5ns7YgNXOnRViDs9Pw+8
         V4Y7vCAGFLyNX7K7lJqCO6bu0zy7LZO8jH9LvKd6nbt/Obe6zQkDvJW/MbyAIQG8
         8Yb/OmUh4rrAwkm86WCWvPhyCrzYrz685J+uuyHyGzvcI6a7E/60ObWO6Luq6Ca8
         rAD+ug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7/TTuigE2bu/7wk8df4MvMArILyiwBk8
         xAa3u0Foujr+fpy7I0I6vAxTPrweoEq8g1CyvESawrvVDKA8wvbFuyU7oDr+Obo7
         L3K5u0pF0jqqn5+7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwHOpW8J1jLvIlU57xg9PC7+VpyOwMWwrsfA4C7tp/Bu3S3wrvrEUO7
         MXWNuVbRIz3rAmO8w10qvLNgbLvy8Y66ZQlXPLovkrunO407p2s2OvaGkztV4hy8
         fwg6vCAGFLyOn6e7/xwBOxtn1jypOZG83MBMvKd6nbtFhZU6RaMAvMqSL7zVWxC8
         ru9QO0xbO7t6p0C8ddFpvCeFFbyoSXI7UchAu4HKrDpP+227kaRhuod8M7yQPSy8
         4KqPuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgSyGmOkTRJ7zQQyA8df4MvMArILyiwBk8
         6ZI8PX9VyTuStQm8dpg2vCIuMbxzoii8OC+DvHqjsrtirUA8+OaRO7APcrsQUIi7
         jl0DPG6z5Tsgs7S7yDNhPLaST7xbsw+8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzEjqW8ix2+vESrtbx1tj09ZH/iO1eXAbzm6h28tX9VvOfozrs9L+E5
         hgzlO6qDz7vgU+q7w10qvLNgbLs4Eae7ZySwvCNNnLxyex49oyPkO7rCc7uZP8a7
         y57lu0XpO7trwJY6bhDAOlcNMLuuyVq8d64mvKd6nbsEdQa6z/JuvIv6N7zbwB49
         xLTSO8+xnbsPrYa8M3iUvFWXILxfjfm8+CgGPbSl0zttH6K7b5+tPHzdaDxG6wa8
         mYoMPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAggI3hO/7OQry1qds79dbxPOo3rDx2a8e7
         Kk/qO3RHiTyfCKu7wUAGPRCD+zyfDUY9TQfYPCcYhjxEB4+8Y59ovJKKXLxV40O8
         IKmMPU8eSLzRgye8kHKvvM4AgzoqplM7q3SkPE+Giz0j0pg8d8LGPPzqZbuVyQe7
         7T/Nuz2p/jsUfcq7Xw7VPHroZrxZLks859MtPAEW6rosBCs8aH4MPKolejzJiBY8
         JEE5vHp88jwFP028jbsQvLNgbLvdcZM7VvAHu0ayAzxUe1E8gcGuu4IeSjzMM567
         g/FTuwfEgLuWroy7VyN/O+BakztxF3S8oyLxu6d6nbu9QYS7lm5VvHG3RLuHSiM8
         GuL4OwXtQDvj88E76GOWO5TB/rvBH6I6CQhsPDpSF7sppNc7PnEJPA8gyTvD2827
         8JCRug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZ560Owp9C7zD2ow7hY8HPeVyxTxHdOC7
         1m/SOj205DuwjuK6IYMDPfENWTyCR8U8E/3pPFeA3Lu1YCA8vHGBu6A/QrzV60C8
         8UDmO65hODw4XUQ8np+svFjjHjy9LNo7PTYKPZGK/Dvb+r+7EqZuu/zqZbuVyQe7
         /zs0PD7xADxxewC8RbPZPDZ9RzxMt0G7XwsVOk5ZRTs3VKM8pxu2PI/vkzx5AJc8
         s76DvLjH5Lsr+zO84LbzO7NgbLsi+Xw8uQCrO0kHvDy4nQu72Gaqu7FbNzyVMbQ8
         pL2wPGsKdTyTx6E88eCRvGZAhjvb0Xq8+dazO/u5Obs4TJ08jUYfPHGevjxNHie8
         O5O+vLs8gjyIjo87HSWYPL5lFTwXdqA7EwNsPEtakTukXCE7YlAQPGdZKjym+jg8
         n1OqOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgzpuVvP0gPLyRa+Q85OdlPGgvFT0NYwi9
         JOq1O2/o6jsuLOS8BdokPbzPMDvrHGI9xsvFPCiKED05O9U8mZ5jvHcSd7wJY4u8
         vjVrvBCwoLxWgT+79AtMvKvyfrkqplM7bVtSPDCORD3b+r+7EqZuu/zqZbuVyQe7
         dfsJvHl2Cz2S18c8LrLUPAU5xrz+wwI8Bwf0O4TdCr2NqCM89uuZO0bSkLqjgR48
         lnZ1vAepvTyOV528rjLuu7NgbLsFmYs84HGnPHsOwzvPXAQ8Ke8HPLEQGb0uNp67
         guUcvJYOE7wFBp677V8QO4ug8juFgai8lY41vKd6nbvV3LU6ZlBWO7dmM7xoyFM8
         MV4VPN1TK73FceA7grmQug/8D7zUIhg8gqAUusapjjsxe4S8k9wBPG0GQDuOhdi7
         aqKwPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgzsZBPc9tFLw0U/68mdykuwyeDLoc5gi9
         eqcDPAbzDj304Sw99bsdO6iq07u2py07m/SrPMb4cLwkwWy85NGmPKyA7TxtKJg8
         3rg9u0MteLwVvE28aegEvdwi6DzZpBI9ao/SPJGK/DvXptE72KxVPeub5juVyQe7
         fDDEPPD3Oj3wJJs85FOpPNn0xLtTz2I8k/LdPJqFZTwyV1c8fyi+PE5evTvWK348
         fMXfvJ6eZ7wN4mg8GzXfO7NgbLve2gw9TAZcPOPevjzI/ok7sQeoPDCbmbv8V8E7
         KLYVPANK6zqh14w6nIGUu+UuFbyYqy28bneJuvu5ObsuWoU7pxOGusL2DTzSnK08
         JJu8Owt2IL3Qsn48lc6oO1WXILztbT082lPwuvov/TxNrOM8ejJSOyEimTy6//E7
         UVaSvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgviZRO9vTILsuDxG5u1crPOo3rDzSBQa9
         mmSzO6Ug67uxG+U7/Ig9PVJuMzxFPrE79mi1PPs4RD3bzAW8sCA4vE7vbbzikIC8
         cX1bvJDml7zRX4q67zYZvB9X7DvILAk8o4dfPJGK/Dvb+r+7EqZuu/zqZbuVyQe7
         7T/Nu6iyzDxWpsY8uP7EPNn0xLsu5Gw8LjQsu3vtDzzbh9Q8M57nO7g5XDujgR48
         3T2NvPjghjwh2Em8fmymu7NgbLv2Wzc80njDO08A/zss7448tQS8uo+RRzzY9Pq7
         buMavJ1MJrxv2TK8yE4ePN6WZ7tS0R+8bMM6vKd6nbvFCS+86CXpvMPJEbxzeGo8
         5d9IO+2LETwd/iI8Fu0NO+dzPLvD0JC8zquDPEu1NbsVkeI783Y/PHyoPDssQAy8
         spY9Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgTVkdPRoOBrzYVce8HPG+ulKwJjtFaAi9
         29mzu43elTy9dJE8eWfSOyQxqDpeTJw8IuGgPK8+LzznQoc9iBBlu4TtQrzDKHy8
         /OlLvCg9mLx9WiS8Te9tvOpScDwGcF08AAM4PGMhgTzaX405EqZuu/zqZbuVyQe7
         ETgbO5KA3zwPgr08rpamPI8NAbtQwcw7z+aDPN+4urr4kvs8PKmnPMU6QDws8qY8
         gWfGvCsyCzxiBoC8iL4dPLNgbLt9u6E8fFFwPEw+pTxVjX08XAwIPIw2WbzB7zA8
         95MRPGMVezuuY746bVeiu4QAU7zGNn66MfNPO6P6Ybph7oi5qKWIt91oBTxkTag8
         ydMcPDzMDL3/x5873i7JuoxJe7aXjfK7KfbTuuKZTzx0yqI6mSARPcIQmzyLGSQ7
         n0X8Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfOC2OtoeKbxF2R88u1crPOVyxTz8Pwa9
         i4iuOc4KGzxFKtG7HMaCPZQawDuwKAA9DE32POZedry4nHO8QiNUvB8iCrwgBaY9
         Lh/Bu96Vq7xeZE28YRaFvFafwzsyQyU8kN6dPDGf9Dzb+r+7EqZuu/zqZbuVyQe7
         ykf/uofn6DxT/cY8y9D+PCtGBTyMXII7DWkOPDByLbzCkAk9hVWVPF+lNzviXUY8
         YwJ4vIHeVrzfGvM82KmHu7NgbLvCx5A8hAOQPMkGpTxCLf66pWmeO+sX+juh8BA9
         RMbtPNQD9zzTrp48dXhAvEEznbt1zB+8hHosPCUIVDywwCU8NhjPO2G76zzR3IC8
         V+5DPLViyzu1iJ27sj7pO/Mdm7vC46O70ytSPIpPKTxPCdO7yWgKPcvB7jxVAtI7
         eAGGPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgkEarOYkMHrwdJSM8uP6ZPGgvFT3nkZK8
         Qa91O9BW5DsmMLe7XFk7PYftpzucmfU8xCLyPKASxjwKR3+8l6bJPPhic7woyY68
         gUZyvIwYrLw0pFs8W7sHvVjjHjx1BtE8oNVfPZGK/Dvb+r+7EqZuu/zqZbuVyQe7
         BArbOyv22DygSUo8aR7wPLBhJjz9nKk7JILIO7FLsLtrrGI9tzEOPdGq4Tx2Qw89
         cIr0vJbzFboXlUA7wtZcOxuVrzxTjAE9hmvFPGdICT0NMkG7+LP2O32rXTtZJP88
         GjXZPOL3Az3eG5k8Ac/su/qvibsW3x+8eY9APFG5MzxFlOo7b9t4OzYP1TzafF28
         e5MtPGn0Mzvtfrs81m1VPFBCsbtQG/07/ws5ustmADznxDo80B4GPc8OGj0YydE8
         YyzcOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgDUqpuv+337vO6Ag8df4MvMArILyiwBk8
         Ra28u0Rc4Dr7QZy7TTQ7vIkGMLy6PEO8K/GyvK7euTt+hbS6zmI1vBfCI7x/6LC7
         YUj1uxBu1DyEosU6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grxt5JW7W3zevDZ9RzzP2++7WHcMO3+Ymbv5RVG8KK6ZvPzaP7wxJ2C8
         7mVqPEj6T7vTqyy84RwgvLNgbLtlimy8g7xku5O+mLwBqBK82b6AO4DiCruu6u67
         rfAavIbVNrwsGzK8hKYaPOKQv7s+e768EPAlvKd6nbsPHja8m4sJPEaO6bsAXx28
         dapaOzhRAbvThd67NiSkuyeFFbxRpqM8L+kTvE5viDsjXAC8F+EWvEInbLzEkyG8
         6wg/vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgxQKJuU6d67v2tgA8mMiAPd+t3jyYnPU7
         lgaAO50f3Dmvumy78vAvPMmtHjxn/pc8g4zhPLE8ITuLClu8xLyKO3M0gzzPHEy6
         c5kKu/xNTbymtIg4aegEvXSHCjxvhnk8L+sGPdKf0zxUeOI92KxVPa9v5jyVyQe7
         BlOUO+tLzjpCypy8f12vPN9nlTxghTg7bcNSuv1sBDvK7YY8rBTaPMJTPz2zw9o8
         /tqtu9yKFLtTspo8CuZ0PAQJEjxTr9w70hApuxmwvTwroD87aHYOvHuppDs3FpU8
         G6DOPN61Lj3bneg8zl9NvMaqkLunIGE8956YPCUIVDxDGLA8ZVwXPJg0wjziqEM5
         qkBlvOKaSzy3xZ08lwMJPfQDyjyRpgu8pXdOOaSdILoUHhC7Qiydu0ErY7qTc0a7
         4prAPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgTqZAPCBRTjs5Uly8u1crPNro9zxYTgW9
         RQjHOCJWAry+y4s8g6aaPFIpCD0lbhw9sj2oPB+PQDwEa6G83WRVvP8kv7uFSU+7
         ffRivJRhpLwBnwA9NAz2vM4AgzoGcF08yLZpPVXeGrvb+r+7EqZuu/zqZbuVyQe7
         vIKyPKKoED39v4887jmYPKH1pTy5/JM6T87QOIcV0TvF4N08+KnUPMWlBD1nTAU9
         C8wlvJ7BITvkNLQ5HGi1PLNgbLv5ttY8QQotvFiPyzwtRa04GXICOzxVhDsaJdo8
         RjjMPNgtNT3/geo8r0U6vEm1VrvDyYA8GoZePDl+KjyB44U8Mb3DO4rOwzyGnTS7
         rmbTO1soZjzfORw9I3MkPcsMJj0O/a67pbZ7uhU58jufzMS7lVF8PIK2VzzyxQ47
         M82Oug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgxAoVuW0d4Lsa3vE7df4MvMArILyiwBk8
         QxWLOrnz1rcZB0i75moVvGx3ULznlha8eDhFvIj+U7wOBii8DDNzuzs0njw3XAU9
         ohewuoTVC7xwKk68rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwOGmk8xSANvCURxzz8GnM62vb5OSnOi7t2Ape7Q+zDOUv53DoG6648
         rGKZvNCao7zpAjI94RwgvLNgbLvS/uE8fR3wPBm+RztljOk7UEmXO3wpBLq/0647
         PVyHPGFsyTwgAM48/TOvvAbVFLqGYaI8xW89PKhGFjsX4848rU6UPMAXfzy2lxs8
         Xz+POx+pDLtwPkM70KqPPM3Oc7tATqY8XY6ruDG1tjgKzpC7GxhWvLPeb7yQPSy8
         kCxyPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg5Z6PuxiyK7zJ8nM8jzMWPd+t3jx7Lca7
         sMpaPC/RtztjAXm80Bt/PSDc2zvagYk8/esLPYCBwLs91pm8Dwo9vKX8yLuYIYk9
         Lg/Nu2fCnLy8WEe8GLL7vC8PqzyqEd88GM2+PDCORD1jtxc9EqZuu/zqZbuVyQe7
         8IiGu7VMAjw8J5w8NHIEPYzOBzu/E5c8bvljOz8rvbyHBXw8jGPHO8R/hjt9eiY8
         52Kpu99xCLwAuGQ9JVBmu7NgbLvMtCo8rbGCPNSGCTyuW488EX29OqNI47xLuas7
         +2wkOwfX6Ts+yfU7FriPu2xyCDwOxgM9NwiGu/u5ObtYVXA8AJcBu+/LNTtFOO48
         v8qMO0LdJL2YO3y8+lhivPhyCrxOcx+819gDOpjbLzsW3Du88QLKukrINjn3McO7
         /BmfuQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgLjdwO46dNLzPFAw8u1crPOVyxTyeqgi9
         xKGFPPjGNjzcoce7kr4KPWEe3Dz2ZTg7pFi4PK+JZLw4YZa8MbEMvOYzyz3f4We8
         TxVkvGWRpbz83CW8CnjBu+7aJrwODa+7dUiXPAdEQDzZO008EqZuu/zqZbuVyQe7
         8IiGu4fn6DyZsr88T5HHPEkehjtRVYA8sZlCPL89w7u2tgg9e9T0PLgN+jxQPBc9
         lu0LvapDGbvrkpm8clEfOxuVrzzrgd88a0qGPD8m/jz0X0o84C5aPNSpg7sHsxE9
         nF8HPctYST0Zpi89wYXXvF4Xb7uNLhE8jETKPCUIVDyrN+M8NMTeOwdiBz2Ue4I8
         YkQ1PP4hSjuL9tQ8/UvmPMXxvjytghc8axGIPAlaYDxQ0sa7Or/SPMCl+TyDJIc8
         HENVug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgu250u6TZq7uutw88jzMWPd+t3jwX5GS8
         2DCGulngOLvfBHG7SfkkPB7/lzyAahI86cSePKienTs8Uh87CbKNPCpfDLpWLIa8
         PKosvFpThryfrEo8MZVzvFafwzvILAk8ytYqPCIgwzzb+r+72KxVPfzqZbuVyQe7
         PSePPLVMAjz4HNk6I3uWPB7ahDyg7PC6RM65u345vjqmPXA8gBHhPDYNbT1gMyE9
         XabYvOA3iTxWJom8bsnEPLNgbLvRDzU8qpEwPITBvTxz0Xc7J4YvvLUIcTwRgYE8
         Jc+9PF3/Lj0U6gQ9i4KYvGEzgzvKnqM85Fd4PPu5Obtfk5Y8mqh4PPYwrzyulzG7
         wZNTvFjRTTxH8JU8r6EIPWmx5Tzajxy82ji5OyYgJryZsWE82qKdO1p0gTwQeoQ8
         cy+LPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/lLQOwscIbsGGzu7BgFHPd+t3jzVKzi7
         CLmFO50+jLv6Uxg8wY75O1TlpTwUszU9BbenPMvtL7tjTHi8VLBPu3vFFDx+uYk8
         vQ87uUVjjLx2kE87UGbwvD7hoDycWUE8qo4kPZGK/DvZO008d8LGPPzqZbuVyQe7
         fZdXPMPVjTtbHp68syl8PKH1pTzOwZI7CKAyvIDFgzzCsDQ7PZAoPLuF2DzZytI8
         QW+EvP92szsKEbo8OfTUO7NgbLtRWyo8F96TPF3CATzys506DuiPvNPCqDyqlz08
         MUSyPLFoLT3iOvs8AdSZvKvoHDsLn7o83rJaPJrNFLvpC4s8Lh6fPG2dnDw2qZK7
         T0iDvJOY3TvVL4A87bzgPCMW1TxCKl07YysAPGyqD71tWTA9z1BNvKP/4Lvdhsi7
         4Ae/PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgB0h9u9XmDrxIF048DxiLufQNQTzrYAa9
         gq26O/HjqDrx2B2820mnugqy6rvIY8O7i9juO1mfVbyrPHa8fLRBvIQKZ7x49mG8
         MB5DvB6AkbsIunY9yEyzO+7aJryYzfq6BkNZurgGt7nb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj0jacc8ebpoPDZ9RzzqByg8B7xDO3bZdbuztOc8V0yYPDn0bTxuzs48
         +PHgvE5sFLxyaZW8Ji/Fu7NgbLtTYgc9II9WPMxHqzxgZaY7vIbxuLenNzpINQo9
         UgTIPIUNvzwD0e88arYCvQqHgLyc3jC8BGXtOqd6nbtQKAs92ZiHPC5QzTxtpac7
         bxu+OlQskrt3GKk8a8wUPJTB/rshh/E6vG6DPGo8bjv9VYi7hDzPPCtZqDz6HzG7
         so5ePA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgC1a+u095CbzTs2M89dbxPN+t3jytan+8
         0GOjPOIWKLsGbkK8ZyBLPeOXAT0H7x49lDcMPaZqkTyLzpe7VxM4PUO7J7ye+oq8
         bQpAvKsfqbzbPTW7KWKQvFafwzsyQyU8PhyKPKjOKz3XptE7EqZuu/zqZbuVyQe7
         8IiGu1y+NzxHf8Q7fAgDPbeYaDxs0xg7xg25u1BFOzg1+gk9rDzYPBu+hzws8qY8
         QLG5vBv8XzxXVZe8GzXfO7NgbLvbMLw8mawXO2JRzjzftPg7TZ/3u+qLODwt65A8
         MzyiPN8Zjjwieno8zKC2vPgpArsOLYU8nVAEPKaZpTs558k8gGlwPGEjnjzMBXI8
         nwr6O6TyLzo1OV094xwFPdsnxzsGMQg9Di+luArIorw7Cm08dTm4Oh+TgDwMy7k8
         Caq+ug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgNsUMPSj0tLxWsMe7df4MvMArILyiwBk8
         U/w0vHRV5TxtNc85Le8zvA0zLbxdb028Xoy2vGU8/rl/Q4U8cs28uhqCDbyzZOk7
         8TU2vLU8ADwM2M27rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwuQLC8Fc7hvNK9grt6SlC8ExL5PAhYW7lLL3a8W43AvPzaP7wxJ2C8
         7mVqPCrv77kQ8eK5is0nvLNgbLtlimy8Wk3LvD/GAb3Iet277DfWPOR0GrtYcJQ7
         pVqLuSPhETtKwvg7ZhAcvIhzpDzQGu26rozXu6d6nbsXwx08Q0FnOzZff7lKCWK8
         WRraPEYK8zlBO0K8FVJTvD4OG7yinvW7gN9ZvE3w9Tw8TS67yrpGvD9PiLyFPxS8
         2uNRvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgkRxyO1xteLxWpVM89dbxPOqRCD2Dtgi9
         pksCvGoScDx1wym8+p4GPN4/n7szNhk8hJh6PMpxKT3GKJ68q/1jvBzreLzU04u8
         zKtvvFFVo7zWeY08UGbwvLaST7wyQyU8gbqaPbS1Cbzb+r+7EqZuu/zqZbuVyQe7
         ETgbOxgocDxyes48MHV/PEkehjupdJS7wHmpPEgaWLtrIyQ7wRgLPL5PFTr3g607
         YH85uzBNJDyCxyA8rjLuu7NgbLtwByo8dbJ8PLiKLDxsjeu7M+7APBM5TrpQOLw7
         91RPPA9ZcztWQkA8ez8EvDzFpTx8hb+68nTwuad6nbtPtLU8bC4tPMCwcTyS4L27
         5vuhPFtfaTkrjoI7ZNU1PLhhMbs61AE8yVyRu0MFrTxDSHu7QyeLO1/kCjzLeAa7
         /D+Auw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAguUGjOxsT3jneC5u7u1crPO/8kjxiMwC9
         WYuVu9xVv7sI+ew7pA/cOqsjQj0KmGY7jHoGPJYCa7xBU4q85+H7u3Bkhbuew8o8
         wUhcPUh2wbskFE68t4IkvI7nmjsL8LQ8Bpu3OwdEQDzb+r+7EqZuu/zqZbuVyQe7
         ETgbO8l9sDw4U4k8apFNPFNVyDsCABy83CJmO+ChDrqKMSw7ZdNQPGqmGzy8Vk48
         Dj6NvPJRljyuH3q7mo7/urNgbLuToFc8iBwaPFQiWzwtBUO8+cgePLskhjqN6786
         hLI6PJ2QHDxxf0E8lNYZvKIKzjyYUSC61Ulxu6d6nbvoDIM8HShgu1RWWDxhSvC7
         9KSWPMftBLui4SM8xeR1POLpBLxsj2e7QGJovLdxELwXTg46KrgDuypQMzxQFGQ7
         rJV6uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg0H8aPFBwQryPKJM7QPYfPeVyxTx9kG27
         opPGu7nkPTwr0GC7lT2JPHNurjuOIoQ7GkC0PPqoDD3H6SO8/sbxu9idS7tnfwS6
         gIlWvCxmp7wtFuC7KWKQvHi9wroqplM7c2IXPWMhgTzb+r+7EqZuu/zqZbuVyQe7
         8IiGuyj3uju7uAI7XW+2PKH1pTwIRUS7kNw3POtik7uo6WE8lrG7PE4iMz0qNR89
         /kHBvNQZUjxrN7M82KmHu7NgbLutfIg8ShupOtI1pjwlSSq89mMHOzryoDrP+xI7
         7hVRPH0grjyo8os8MdEWvCvxgDrWspI8EI3Au6d6nbt3e3A7bjVMPB5ZXTyJTGW8
         PYubu0vDUTtpncG4FxI5PIqgsbq1i3M7A2sFOjpCsDvlZBa81NhVOywrazvePhy8
         kEoTuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgyLsjPNW7ETwhs5O8KcpyOhREuDvGHGK8
         2XHjO8Ulu7wYB/Y8y3mYO+mqpjzJwwI9TIpOPOEiS7zHap68dE0NvImjcjxmUrA8
         Et5JPE1hMLy0SJQ6FTt5vPjvEjvILAk8TvnLPFXeGrsj0pg8EqZuu/zqZbuVyQe7
         /zs0PKiyzDzqRM27r8k2PKH1pTw+5pA7GiyOvC0Y9jwFmEQ5y9qwO1EJNDwVlwY8
         piPhuxkIcryi9MU8dCJjOrNgbLujC4c8UMUGu4TAbTsbBjY7g7HNvN5FyDwETFQ8
         D4SBPAyebjyVM1Y8ds0TvFfQhbyStss8JpNJO87Qijmtg488/Js4PIP8azwnEfu7
         blVivEJ4QTyFewI85GKRPHQIRzuTAIq7Y0/mO6zdG70Hgyw9kgtXvE6mMrzTQAS8
         j4JZPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZ2+bO6AlNrzsDP07zEa3PGJqLj2nDAi9
         St+hPEWMXDyqQGy7ASSRPSqA1TxoPiE8mJsNPY97cbxTyxW8qiQMPsn/S7xjsIq8
         +YRnvHMkpbw0EFK8of1cvB9X7Dtszoo8geKeu5CNZT3XptE72KxVPfzqZbuVyQe7
         ykf/ul232TwOVMo8r94NPY8NAbtaE5Q8cGSPPOYZlrtyFtQ8nbEiPF+lNzviXUY8
         mDu2vE3FT7x6xJK8jbsQvLNgbLtyzJI8YTOEPBZWKDyBEow8SuOYPAXWd7vjY447
         +ISXu+sH7rudEZm7yvGnOhKzi7v5D4S8HmAtvKd6nbsrYM+6B5uhuz6ep7vNAxk9
         8/nUO0wvsLuCS727NRkZvFWXILzuF2u8nNksvMGm5DzEgAu7BLwkOQbNm7vzgvi7
         tiv4Og==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAggiQ2O2lnEjzFhUK8df4MvMArILyiwBk8
         RoMhvC9R7btPaPM7lGNru7LOXj1r5eI7djKwO1C8R7zdLDG8xaLOu1fDZLuLBrE7
         xkJNPeeawDu3kw28mygqvPjG0zzW5KY8T2NUu9KLujvXptE7EqZuu/zqZbuVyQe7
         8IiGuxS8Gry09Mo7ySFdO0kehjv0ola8eRlwOzRaSDsXjg68RxlVu/zaP7wxJ2C8
         7mVqPJR3wbtu/Em7fmymu7NgbLtlimy87hp/O2JQI7sN5oi8fmONPHTtdzsSjny8
         sslCvBFfRLwHylS8yfhKPC0AhruuDWq83ucLvKd6nbvgwDG8OKsHvLtXOLy1nVq8
         tffnPI2w5TpB1VK8NgGEvCeFFbzIB6K77Tl4vEOoTrxmOi47SLQKvF4dMzrGipi7
         4ZEHvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgdaH0PL8ynLyL5LG7pqN7u1KwJjtk1wS9
         lz0jvCXyxDyCTj86R8wFvLnJADxMXyW8i3bhu7T4ojyr+8a5xwQiuzUSMDzQ7Fe8
         BtFIvLPhRbz6p4O7b2mRO4GO07sGmcY6BkNZuultj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj0Q7Ye6uYEAuytGBTxgoUu8lnlIPKNPxjo0N5m7wbVxO48VRjrCSu07
         Ph5WvF69jDv+NjW8ueqRu7NgbLvGJMI8Hz6euhyMvTtDimq84UwsPKNAiDsNK9C7
         pUqruuU4Dry7Y+O7ahG6Ows6PDrwnXC8ewXDu6d6nbv4eCK7HJcGu21iYjrgHUe8
         1aO+PBdGLDsxP7u7FbQ9u6xmx7vGz9E6CadEvEScuDtNQmE7AI/Fu+8yKDvLeAa7
         0m3puw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQCHhPEI4kbx4dZ27u1crPOqRCD2ggMe8
         Oo8hvGZyuDxVX1I6dP7surP/TTzbybq7J8rOOwHYeDrbdBi8XvCVu3GCq7uTvWK8
         BF4+vNdjPry96w4908PMu3i9wroyQyU8PhyKPKhs0bvb+r+7EqZuu/zqZbuVyQe7
         7T/NuxHDHj1KlCk8aIqKOytGBTwPBji8cbhAPNKnkzsq8fO7CE43u9qSPzePoI07
         RqZNvJbE9rrj/3K8X85Ru7NgbLvPm6M8sP9OPIyAwbp7Coq830upPOaoITtBHHy8
         RXdbvJ3oUbz3Umy8jidwPDxsUbsE2jS8rGQNvKd6nbvVc1a80rlGvOeHV7zr9Fq8
         Auq/PPytVTvCa0a88hxzvOLpBLyEJbo6sKpSvC4bzTwAkPg5NEldvJaolryq6Ca8
         KCuFuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgJyyhO+Wb8roXTRS7u1crPOVyxTxI8Qi9
         5g38OxnkBLypnTM8adEdPGx81TwjWEE9AB13PBdYgbzcwKe8QY8zvKd8drpOjKY9
         pJgVvF9hqbywmF6809wevE7OMruYzfq6IqADPbS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu4fn6Dwn2s486u2HPGKDtjwzlx47WlupuyPIojx+Wxk8nMVOPHqozztwSF48
         mOnuvGplr7xWmrQ96rDZu7NgbLt4b5w8O9MYPWLBRTxNkxW8YAPgO6E0OjxZVpQ2
         qvySO+CrJbv3/M261QVQOVvN0blFmkU9TQfgu6d6nbuxo7268j6APN183zub2T+8
         5uvYPLDumzrWe4E7Zg00O2av87s05ya7YFz5O3YpDb1ACzA9FTcvvERGk7rGipi7
         SWTnPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgxo6xulUn3Lvq5wc8df4MvMArILyiwBk8
         0bfSu2kqwzq8iZa7maYqvPnkFbxr2DC8Tr2GvBs0U7of9Bw9EqxDPE1mzrtZQAe8
         9zEivKalt7tR6Ai8yDNhPLaST7zEySu8Kv9FvLS1CbzaX405EqZuu/zqZbuVyQe7
         dfsJvBS8GrwMZU08fJ9SvMCPlLygYgq8XSYvO8W4qrsonjq8Mf58vPzaP7wxJ2C8
         7mVqPOlqIjyT8hW8jbsQvLNgbLtlimy8ZGJSvIv0e7ze1yW8bqzYO9whTboSQCi8
         MNlUvPzdNbxrW028xrw6PDvQdjygUYC8TF4QvKd6nbt7mFe8atsFvLKGSrzDyRa8
         cWwPO8fR0rpIgEy8/VqRvCeFFbx2LH28YmoMvOyTOTuwS+O7oZ5DvFJ5obzEkyG8
         tTGFvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgeI7huu1b2LuBDAs8df4MvMArILyiwBk8
         UnPbu+pSUTqf6pO7imUyvEsILLzWlTS87sesvJyxCLqLkLA8nXD3u05CG7v08EW6
         WmP3uwMxXDu+elu7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grx41G68Wq+wvB7ahDxB0RS8phEuO6qgvLvNmEe8Xs+lvPzaP7wxJ2C8
         7mVqPP21hjxoAeq7NH4vvLNgbLtlimy8JX8/vCAFnLzWXyW87dd3O8IWirvL6/m7
         e5aEvIbVNrzIiTm8KwAbPJEmnTyp1Vw7L9RKvKd6nbubcj+8JjNIvN3wgbxwuwu8
         I1orOhOIp7pB3YW8LWTRvISpK7z8LMW8lLg3vPwPtjvF2we8u2AAvHboN7zePhy8
         ybGeuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgWj6gPFKY/bvR3wy8KcpyOhREuDvklAG9
         NfWfu7yjKTwFKgI8pR66u6ZpIDzJfHE8axTsO2HT0bttMbq7dgoRPVfIKzxL7zS8
         xdQwvN35b7wUq8w7U+mHvAX3Wzyh2Zg8mIPPOqhEHzzb+r+7EqZuu/zqZbuVyQe7
         +3w6PaiyzDxxMsS7rA2SOnOxJLzlSta6PQldPHduWjsqO6M8YGF0PCS/ITzFDoc8
         /sPBvCnY57u7FYm8wPf9O7NgbLvPY5U87+4ePKmMYjwdcD07zZh8PBgSHrxQsnU7
         7lUBO/muvbv/opG7DICsOmOCB7wC7EO8VeiUu6d6nbuEjFS73LiCu6hD3TpXMsu7
         8T4ZO8Uwk7uRuh88IGABOuLpBLztbAQ8PNq4uyo4vjzmopQ8aOEIPOKRbTxPlp06
         kr2Guw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQCUVO0bTJrxiAxE8X+fLu1j/bLvjtAi9
         OsrBPG5r4TuS9cC7kSbYuxgp97sr3iK8NMqEOdolE7wQ6pY63E+qu/lrErydfxC8
         rxa0u2VNej0NPsi7+hIjPPAegrtbsw+89NI4vOltj7vb+r+7EqZuu/zqZbuVyQe7
         7T/Nu/D3Oj0lMbM8ufxIO7eYaDxrZE88h/BVPDUSDby2icA8Ek6TPNtfSTx5AJc8
         JV0HvD9pgTsaanG76rDZu7NgbLs3Mpg8qWZxuxqboTzuCk48rBHaO36FVjsg0rU8
         Dce4PPcHvDwmIs08wZyhvJuvNTwsSYE6lZ3OO6P6YboIwcU804E0OtSPuDzIjsA7
         TofQO6m1Hzuwr9w8EjjbPFLShDwHXKU792CTPApRqTzFJ3q89A1zPAmSSDwsQAy8
         yEafvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgkmPlugxs2btRBgw8df4MvMArILyiwBk8
         1WbsuwJRhzqiJ5S7L8szvGBmJLyGLyq84luZvKmetbr4wE48MJrgu+M6Frzsn6i7
         lQduO1b1ozwx1JS7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzHwWC8DfOyvLeYaDz0Tgi8+uIFOw1tnLu3jnG8U4e5vPzaP7wxJ2C8
         7mVqPHa72rp30bG7w10qvLNgbLtlimy8cLXBvIUVxrx/1Em8AybBO3SPF7sSzt+7
         +qXxu8Pg47tJ94i7vlUlOZpmCbydBGW8jtYxvKd6nbsghx861QFWPDOJhrtVDie8
         YQJoOx4QLbtqgfm72eBBvFWXILwLeSu8YPcjvJi4kjtG8fu7GY41vNk5i7zEkyG8
         1zoNvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/31hvJfctDwnHD68wmdfPeo3rDzF+iq8
         q07eN9L+IL3aMas8LUrEO5kRsTzsrDE8S7bTPP4sQzvjcIw8gjZmPM0P8LtGif+7
         UMf+Ob79DLwATJ67KdxFvT6yFz2ptSc9EOB5PIIf5DxgcCM+OvyjPQRqHj1212g9
         G6YxPQsaeTp167y7h7NkPB7ahDwM16C71O5LvLUr0TuFkxc8+2KcPNxoBT0MBJM8
         D0efvKujnjplQCi8e28CPRuVrzxiJL486K45O1ZGfjz60uc60Do2u6UCjztc25g8
         Y0SPPAVs8jyTx6E8eCGgvA0tO7y0IJ08rRx2PDwCHj0CPIc8pnWZPFHkljxnw7I6
         rEZNvD8hNDxcC+o8DLHDPPSRqzy+0i08uv1XO4VFgLtMe4A7QiOzPPie2Dwko1M8
         EI0iPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgJikBu63QEbxygzY8JfLyu5Zr27uiwBk8
         5LGvuz/BjDtqnuu7SHIAuprSPrwx0re7AZkCPNheaTsPumm8sEolPUWIgDxa3lu8
         NKoavFv+hLwYlom7euCqu07OMrvp/6E7yENMOmdDYTzXptE7EqZuu+ub5juVyQe7
         /zs0PPD3Oj3d2Ew7R25hPPCVA7xl+8M7HS/6O51Mp7yWQKE8jk5kPFLbdjp9eiY8
         aYFEvIwjiTvV5K28g+JLPAQJEjwxFrM8IrxnPGA2dDw2PBA8P0g5PH+E3Lzw8R86
         fQcqOkh2JLwXjwC8J/mkO1gz1DvuOnq820MKPKaZpTtYNW+7uLcSPHiSlzrrmMA8
         puEUPLK+D732Cy88qdGTO/hyCryM1aA87TwHvMja8DvbwQS84UM0uS5Y5TtjG/c8
         FAq4Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgKOPfu55YSbyp9Jo8u1crPOqDczxCswe9
         +pMTPP78PjzVnZy8WQZgPdu3UTsCpzw9njrIPMwUgz3+4S+89zhbvJYWe7xxjIm8
         DodvvIsSqbxwdVO8WEyNukpG/LsODa+7fyNRO4If5Dzb+r+7EqZuu/zqZbuVyQe7
         dfsJvOtIlDzJd808ewrWPLIdWDiaJkk80UpEPBnymrySo5g8DBTPOjYmNrugCIe6
         B6n2u9/lAz0qoOO74RwgvLNgbLsWiEE6Gt02PHZ1uzrfo4g8PtRePGG8v7xft2+6
         hsDIuwvOC7zqetm7g9GBukWFOTwnQVC6EPAlvKd6nbvPxl86SwITPLYew7vrl5g8
         ez0wPD0nBr0MWlk8DqgXu2wgJrzemgi8DSQXPKjlSzxIBsq70utvPPf58zvePhy8
         NbrGPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgR18hPKfNCLyvBdA59UwEPN+t3jwGJgO9
         VjIYvA33+jt6fgu74lv7OmIFArynKkW7Xj1tO685oTyP+Os83nkHvKC/abyJEFK8
         p9Tuu8KrQrz5Vii7WEyNulafwzsqplM7dbIfu6hEHzzb+r+7EqZuu/zqZbuVyQe7
         dfsJvIS7Gj2lPpU86ybPO7BhJjzTXiS8c3oHPPaDDrsE/sy7UrN8uqpXQrvmljs7
         KvrPu2WhIzyZFm68g+JLPAQJEjxsk9Y7FQoIPH5OhLpSalO8k4sQPLhQXrsePv+7
         eafuOr9+I7wMeyS8DxgRPAOQvjzX3ly8Rx7cPFN5kTp8uOa7eyYlO6GC4jrfHCW8
         7k/YO4GVUjlyjgS7yAEYPFEo4Dwu2X07uiYmvFOu5Dto+Bm89rNTu+bwbTvKx+E8
         2gzYOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAguO7fulOXzrvWsAU8df4MvMArILyiwBk8
         sbvzu67VDjvuEJu75uDhOpLqqbkuOxu7CaNPPAw0ErzmBZm8KEUcvLHkRbzSzhE8
         tWkevGLWC7wNIRo9mygqvE7OMrsGmcY6WbKQPJGK/Dvb+r+7EqZuu+ub5juVyQe7
         fZdXPBS8Gryrrds6d4UVPLBhJjxseU28svWqOie5bLvhIQe8xlNhu/zaP7wxJ2C8
         7mVqPEybQrxbFps8JVBmu7NgbLtlimy8sG1yPBSP/zi0MYi892Ajua+lRLugmDO8
         KneHu4uLXLwszW682kpoPOr2PrzHDHQ7j/lMO6d6nbvoDXO85DhWPAZISbqAZ5W8
         g9Wruqu8hDqL6Uu8GDUyvISpK7zLrRU7t7FLvKET4zv92By8AMGsu11x/jqz5PI6
         97LwPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgdlmHuj6uFrxNdy48df4MvMArILyiwBk8
         JrJyOwY8fzv8ufi7dxM3vL+fU7zGIja8/HuUvGTl3bv2m/s6AlRQOzvQAzvM5h88
         A33gOuqsSjvW1PW7/+dVPNI2O7zEySu8vqYrvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwaIny7O4GkuyURxzyw/SM8b7yYO10UlLs+ueA7uBvsO00Zdzwc+5w8
         e9/vvNcijryGok49is0nvLNgbLtrCZk8W8jFPNzsPTyMgp+7rs+pO28qJbrvUkU8
         rwNpPBjGfzxQfZg870udvPUQNzyiZfI8NFBuu6d6nbtHx2E8Pt6CPDi6dzz+jVe6
         ihfnO0i7ADtu57Q8B2rDPH1UvLuZPKQ8qZ04O1P3kTvbQA28D+14vAmqgryQPSy8
         BWfFOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgLIg/O6t5Erw7neQ7u1crPGgvFT1ZkwW9
         2WriO5BFnjuS/VK7G7wIPSzeBbrcTA08QO+hPFdJebwiOZy8xWJNvBBO2zzQv2M9
         R6s/vGa2lbyCOle8ekUbO7aST7zEySu8BkNZulXeGrvb+r+7EqZuu1ULkDyVyQe7
         fDDEPIHdLD01+MY8QpyiPCURxzxwe/45c12vO9u4lruzZ6g8iI4hPEv53Doc+5w8
         b/qTvFtsxbvbwsU8FBXvPLNgbLuSesw8hsjXPJOr3jsEmwK8SZPVO9abwLtqLow7
         CjYWOpNG/rs8YS25p/OIOsMf0bviFp48J42HPKd6nbu9Thg7WQuqPA4JQTmintm7
         ZOmLOzibL7s1VhO8iAFuu0eAczxUzl08XR+5Ow3ExjtSn5i774ZZPUeC7DwN3UQ9
         mIsDPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgDkpHPLGOHzvxnlW89dbxPNro9zwcKt+8
         TAHkO/FQSbyQMsc8q50CPFbkljz4eqg8CA66PLeHJrwfWR68OctyuynZArzY9sG7
         WP6FPc7Nwzp/LMq7ucoOvQaZyTzZpBI9o4dfPDGf9DxZBss82KxVPfzqZbuVyQe7
         uipMPTvzUzz+wic8YouuPEkehjuWNEY8x0Hju51hlTy4xFI8L67KPBgKujxM4Lo8
         3b62vHuM4rsNPPQ6WNQ6PSVbPj0CGm88mUXKO3CIvDzYRYk80JioO0HXjjvlvKM7
         JmNlPIbGBzw9UwI8F2rPuxm+H7xNxFg8dwolPHxqEzyIdlE8lZ2muipOhDxKcd48
         jxnZO+7gVrzQM9E7ynRFPIHkjzwmoYk8+AmZursyirza7bI8YiaOOjiNazxVAtI7
         1lr9OA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgPy+lPPyqzbsqzS689dbxPOXMIT316ge9
         ePyeOzvlJDxHoYw8viWCPIIIPj1bevw8dPSlPEvsgLxW05K8xw9cvD1MMz0YAjE9
         8dhkvK4FnbyBdVe8ZHQ1vEpG/LvEySu81+fsPKhs0bvb+r+7EqZuu/zqZbuVyQe7
         +ovnPOtIlDyq0cw8JgE7PKH1pTyh57s7amxWubcF8jwDJik4myiGOx4UqzujgR48
         flv4uzHBE7zYU/A8CS6NO7NgbLutY+Q56TyiPCXbkDqr+8k6DUgvu5YcBz2TdD47
         Mb0iPLy3hDxtA4Q86/cGvEY8srs00L88F23KOxipyrrtO9U7iraEPG5BCDwPd4i7
         lQXdPBN/WjySBS68FsopvPhyCrz/OeK6+EdnPN+DML28V1g9Yp1KvCJaR7vFGnG7
         XZTaPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+Ht3uvmsFLxOFys8df4MvMArILyiwBk8
         b9O8O59iQzu/PvO73KMjvPGRSrzItDi8kQcYvEM+cbyftje83hIuu3+3Sjw8KAo9
         Z5JUPI6PJLyj2Fq8yDNhPNI2O7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrynflE8zZygu2KDtjyUzgY87wxDvE9LdDyxhO26u18cOxeYwboTYG+4
         UEcXO38WkLyzzlc9qvPJubNgbLuP04Q7bJKLPJHvqjt1RI06CW5jvAADdTzwaVU8
         mq+1PFHR8TyTx6E87RsfvGBLW7zJGQo9KRCYPNJKhTtPxjQ85nsnPJeWrDxqhRA7
         cbY2vGrQgzwLApo8akbyPGk/xzzentq6A67KO5SHXLwOL0M83n+aO3cxjDplSuK6
         XisEPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgLJ/7u/0UmDxjsVa8rRCePeo3rDyEgW68
         iNhWPPtEYb3rGRI9kh/GPGavMT2F6v08Qb0YPctUU7zejCi8pQ7YPFR2Lz3/OPq7
         G9CXutifZLyjPiy8gr9nvSE9tTwTzEM9PhyKPKok4j0dRLA97CMLPlULkDyVyQe7
         2lNDPZH66rrsw3I8fS0APStGBTya4LA830PxvFyKgTxXUoo8CkTjPKp6aD35uOY8
         GUKmvElIgLziwCI8VuagPAQJEjw2aZE8nCqIPLq/xTzQs9E8B9CmuuVLRLxJoYs8
         I1k6PLDIJDz7Jc47iiu4uxCbT7xFjts8CpjVOqP6YbpT/LU7uFhLPKQ8Sjx+ow09
         4lLbOxUrqLyVYAe8ctS7ujed6LuEP4I8AAniu2Q6/7wkFGA8N+8lPAdIxzydz4E8
         oO0vvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgKH7AOuskIrxNaRc8u1crPOXMIT1WFAi9
         WeMgPYbToDvEfMW7YMPPPLn8v7tkAOk7bmOePMYcf7zI55K8vz5SvK1rhj3EDqw8
         Pz9FvMqikrzsjFW8it43uNI2O7zEySu8WbKQPKhs0bvb+r+7EqZuu/zqZbuVyQe7
         8IiGu/D3Oj3gic48Dm2sPNn0xLs2ggY9CDk/O7CVyLpVEI07npc8O/gYQLriXUY8
         G8CrvAfBYLwO3jM8myucu7NgbLvvjus8ocAoPCaPVDuBbek8l4plO71xnrtuBwk7
         TiY/O72nYLtxRPY50oITu5wZ3jpc0PI7gDiru6d6nbt1rN07nS28O6cxgjthgg89
         uLfVO57wW7y9uRO835jcuw/8D7xGu+26jEO3OyB9bLrpm0E7lIKOPFiJjDzXjxA6
         zaQPPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+wWbOjSbJ7znOyE8l3mTO/QNQTxUXau8
         argvPeyyyTuCRwi8pGWhPIq1oTrgaAA7hWOEPNy0RbybToi80F9JvAkn+boyBiE7
         sa4APBpJhj2A70m8N7WcO4GO07tbsw+8GiIEvJGK/DvXptE7EqZuu+ub5juVyQe7
         ETgbO4rT0TxvCxo8ej+NPNn0xLtPRBw9ZcCnO6snq7sZB/E7is4nOuhd8rpDkp07
         UY9RvLb8QbyPJQk7q3oGvLNgbLslmGY8C8n+Oinv1DnykQI9oMCSOymKxbukKeo5
         lhkdulj8VrsADHI69QkTuxuARrq/CWu73AvAu/u5ObvFv+o7xcCBu9H7trpvrh49
         p7/NOw8cnbvwS3286t6GvGwgJrxBiK+84KdXPBAKRbnmFOm5kY8VPDFo1zsSlRG8
         /XrVOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/RLBPOrpCrz2cji85OdlPO/8kjyxLay8
         8RIFvPUHSzwdw9c7gMiVPOH7Ojx5z5o87vTbPFgtDrwv+Ci8Fhqmu/BCO7xPygu8
         jum4PMvHTz1jk++7TY4KvepScDw/nws9xgqrPAjOTD1+0TA9d8LGPPzqZbuVyQe7
         PSePPI5oiDw4UJE8uP7EPCtGBTxWux88oSBfPLzqnLtX3wo9iOfcPEaQuzyU1cY8
         aTWlvCJkQ7z4n3i7CuZ0PLNgbLsLRvQ8tAXiO2rlxDziWaM8MeZDPMRuebwjlmk8
         BShKPGJVIzyjWu478mopux5+OLxPSMU7TkT4O/z3STuc0rU7LdEEPC6MODw3ot88
         EmoPPIb53LyqCEU7tTvgOSkeMrrtTSw7pka3u+i8QDy8wgY7rq8CPRLz1jxu9Xg8
         Nno3vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgd2izO6IlqrvXG1M6uP6ZPNro9zy89QS9
         oJ/hO0MIGLuBs8k7olbbO80I1LsfJF06AVqWPDw8LD22ppG8sW85vO6QbrwDGnq8
         661dvG7Ui7xjByQ8CnjBu7jWqrvhOee7q3SkPKhEHzzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu7y3sTzxNME8+SWUPLBhJjxjE8i4aMBcux+lgjvIuiM8USiFPF9pkjxuzs48
         qMa2vOTitTym/P67qvPJubNgbLs92ew8WX8XPIgOhzyFsOW5BXUAvCg5DjzFCnA8
         0hiJPH35djxgpr085ULdvJhrHT1Fi1i8/5gCO6d6nbt91RI9Pk9RPBxuiTwhedA6
         FUXRusKZ0zsUurQ8tWCmPFksrzk1i5I7ijWAOhOagLuoVX87VO0UPAFIfDyhS248
         WmigOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqzVKOyJcH7xBYPs79dbxPN+t3jxjJ568
         oUxrPHhQATwhZAO7EcJbPdd6KjyvmgM9lYDYPEqjYLxUtI+8/NcGuzs2eD259348
         k39QvE1rqbxIFTm8KWKQvIpfZDu9LNo7IqADPZGK/Dsj0pg8EqZuu+ub5juVyQe7
         7T/Nu1y+NzxLl688CzHlPLeYaDwC7z08ka4NPAN+3zk6y6Y8UR/kO7CNFTzCSu07
         MhYrOmegBLyLfoo8mo7/urNgbLvgYEE7QocAPBvBCTxr8yc8G7sXuvzeHjy/VpU8
         DIpnPLDIJDy6hXU8p2dAvOgqXbw7Hr08WrT/O6P6Ybo/NI48qQl2PBE8ZzxjYPM8
         piw1OiBagLyutwc7gFCSO0/xpTtMXYo8TvvouhPzAjx7JEY8G3e/OYp6mLuBPcg6
         /c40PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgMbZmu1ttpLuD1Ag8acGjPNro9zwS7Ae8
         1P3cu9nU/LlVPo27f8CtO5W1ILtv39A6ig+cPIVC7Dz+YDS8IQ2CuyWfKjtVGXq7
         p1D7u8OIg7wdOBG8QjnzvIpfZDvfHO08L+sGPXKgsjzXptE7EqZuu/zqZbuVyQe7
         ujn5PNUWpzwZuKu6PepzPB7ahDwo9Qa8nYjnuzUk/DkJ0Y87UUtqPO7Z2zv8MnY8
         nrkrvBwaIj2E00q86LOEPLNgbLtSG2s8EESPPLQGUzySdP27utSBvHVm5Ts36i48
         jqyJPHFSgDzClFo8RVwfvCwWAjz8C3g88CNIO6d6nbvu+5g7iTEQPIrljDwlFE68
         ywzCvIrCMDydIri7uKasO/zt3DqBoPW7LuHwOF7Ut7matde5vMerPNdAyzwB/Iy6
         uViDPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6VZmvOp32Ls5bJw8df4MvMArILyiwBk8
         84IVvJ0f3Dmi0C28YYjSO8wgFTqlqGy7b+MmPC5VBT2Fhge8pqMCvHusDjz88su7
         lx5WvLUdlbxh8C68GzWTvI7nmjtvhnk8M2PFPNKLujvXptE7EqZuu/zqZbuVyQe7
         fZdXPBS8Grzik5y7CFpBPN9nlTxDLIq71D81us1sB7w3aDM8ldGIPKpqwDv3g607
         abOHu/4TfzzzrD08FYzjPLNgbLsTTDu7Jcn1uT78aDzfW+W750FEvCAdjjutoEw8
         kFOSPECqfzz/z348V5MyvNLfMDwsTF88Q7L9O6d6nbvgUNQ7kfIrPIZjkjwwIjW8
         9oFTvGPvWDu7Gk27RnAgPDotvDwtiQG8FVrkO4iICroIPvW5IUoJPV+y9DwmW6c7
         CXvPPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgoTFPPDEqqzubdIa8u1crPOXMIT1Y/Qi9
         BV4NPNK4brzb4uo8wDaTPIMnSD3bzHk9WxQXPFqicbyoAZK8bLI7vHG6QD1GMRA9
         XgQ9vArUmbwnyFC8/5s3u9I2O7zhOee7AAM4PLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         +ovnPPD3Oj37oc48C39PPKH1pTyHcMU7ClVevNsmBD2xk0k7/22EOs/WQzvWK348
         TgcQvEUDTLzmNRQ9OfTUO7NgbLu72ow8WM2cPHGoEjsaWRY7hlYyvBhX+DyNkis8
         pE5TPJTO6juGWTY8v7Cou7uRVbzYnBQ9oV0gPKd6nbtz7i08fZSBPA+4Pjx7+hi7
         4wdyPERB2DsTc888BBggPAAZBbszPOc7a75zPKDiFb2aCVo9NHI8vDogfLvGipi7
         8YS1PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgjBtiPGN40rsRSaW7BjyQPOqRCD1FogS9
         pnUIvBXy2zvLGxA7aocOO0PhJ7nFm1E6vZxHO/vYVrw2C3a89n1FvPXvTbxwPkq8
         Uz2kuyl9mj2ZaRA8sizcOs4Agzrp/6E7GiIEvGdDYTzb+r+7EqZuu/zqZbuVyQe7
         dfsJvIrT0TwdhrU8OEf5OytGBTwWCxO8UszLO/k6SDmq1iG8A+wqvFLbdjpVcy48
         lm6xvC2wH7y9bDy8NH4vvLNgbLv4zL888uMZPAF22LuZG3W84XeGO0CG9Dp0wzi8
         Rsi1u5K7gbuRjyQ7ZlQOvOdvBjykahW8mcEdvKd6nbuWQiA8yyZ6OhAMrboABUq8
         fUgHPAyvjTtASzO8hBr0uyeFFbxUIVo8bQeru1x9rjqC3tG7e9RBvP9cjryq6Ca8
         3nCQuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAge7wMPeJezrswKbu8X+fLu1j/bLtzbAi9
         To5JvKYAQzyXfbQ7FvEnvH3IHrzo2yS8kfYrvPA/C7xEFa08Ry8rPX+yQbuPHNK7
         zWwYvND4Wby1Jc67b1A/PAl/Erxbsw+89NI4vKhs0bvb+r+7EqZuu/zqZbuVyQe7
         7T/Nu/D3Oj0VpSc8lOlEvLBhJjwscj68RlYiPDbuKDuNSRm8O1QevHEQTzm2XXs7
         mZpbvP42I7yency7/tsVvLNgbLsm0y88jPHaO94P3rvpWXq8rKUfPMlOOrvuezi8
         +McgvNRixrtqbi85V19VutFDpjvgfYM7kgkavKd6nbu/sKE7wuMyOriOxbvvTHW8
         k4VBPIt25DssC1e8MDdAvCeFFbyQb1a87Hnzu0rIazsZEvS7CGk0vE2PYrzD2827
         JprLuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg9HeDu6ar37t9MS88df4MvMArILyiwBk8
         qmicu6BflzpLpNG7Ksg4vL+NW7yhTUq8reWlvN6Z1TlBgFo8FJkVu1tnFDi9dBy7
         fZ0UvCy0NzyqVti7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grz6/Ja8K+uhvDZ9RzxXKAa8mQCcO5eiqruHUB6820BBvHEQTzmrdb07
         q/ZcvIc5KLyPy2E8/tsVvLNgbLuWE1Y8XF4mPP9qM7wwBmm8SboDPOpCi7u9Jjq8
         irVLvLA66Lu+oQ67NabLOh3lCzyRawM7+scavKd6nbuNSRE7rlesup5LI7zmCWi8
         Y+tAPF2YKjtS3g68JALyu+LpBLxGfCU8Uy8CvCfKmjtRoTW84DcNvATG17uQtt65
         FZE0vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgFaMbO53wDrwJiew7df4MvMArILyiwBk8
         01wwvOyyyTufCKu7WB6hO2O/NLzTgjC8QoNZuU5sWTvjK2u8H65EvBl5Ubyer3S8
         9sU0vLRhS7xG0js96q0EO+7aJrzhOee7bVtSPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryAz8c86X+cO6H1pTx5PCW8IYjROy1dwbv0fqo7VImrO1pfIbw9WSi8
         0kkQPN2amzvMwOi76LOEPLNgbLuMbwG841CXPPLd5ztxFP+7m4YGPNKRW7sHsUo8
         MOgKPEOXBrshtX45IW4Cu23hVbshEn88dvc+PJrNFLsEerw4C+yYPIqvITw0ZWC8
         NuTSO5FkprulE546100mO7m/Gjte7Uw8Y0EJOTVZ7DtX8oi7wUkNPUpguDx+ols8
         ofijOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAglx0dPKEeLjxg65+8df4MvMArILyiwBk8
         SCAuu4FVibyxR608ygvRu7uOLbwYARW8jq61u4PIojvmPQI83vmduvt6Abx7v2S8
         JBBouyndaDylYro6N5xKPEpG/LvEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8Grxe+Iy7ON+UuvbMRbyDsE+72WOkvNoSxDwBIS28GhcBvPzaP7wxJ2C8
         7mVqPPEDuLuT8L+7UT0lvLNgbLtlimy8vpmMvPp6aLvsFiO8gF6evNR5tzyiRAK8
         aN6rulJ0fLx8gpS8WHGkPI6k9LsErwC8TF4QvPu5Obtqs6W8znWGvN09iDscc/67
         lO12vEdtoDx0E+U6mhEGPPMdm7sIfzI7lZGpu9XlnbzDC5Q8yulIvPH8TbyQPSy8
         E4TcvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgsMQLu/u+Qbs+4aI7L8zKPOqRCD23vUu8
         /LETuzDhi7u+STi6RHnSPLsRnDwlnpk7UGK4PMHuiLgnAYy8+7JBvPSL37vuf5+7
         7VJzPdYM3DkDQ9G7RbyKvI7nmjtA+8I8AAM4PHKgsjzZO008d8LGPPzqZbuVyQe7
         gOAQPOtIlDw3q3S7o9G+PB7ahDzo7s27oMuvuwbquzpCzlQ8Fi6ZPKVQjDwkOm48
         0h34u9rPjzxvAva72pvsOrNgbLvtVfk7xlBBO9FulTw0Lje7I3eJvMlUHzyBAo48
         dwSuPB6AoTxvxIc8e65fvHw39zt71w08HTMsPKd6nbv8qCk8fvVwOmzRrjz3RFe8
         itGyvA1FKTy1U++6gHkgPFo9G7unoXa7WZWNOzOarDqhjYQ7MGfyPPw+9TxlSuK6
         +wGoPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAghDiHO4cXBLsDfLi6u1crPOVyxTyPTAa9
         9c7jOtiEAryWRQ884DVkPZmIczxRCaI8qfLuPFj3LT0fpXy8J0livDfBerwKqoy8
         BVdwvGgxqrxSoGs8nD4pOu7aJrxbsw+8XX4QPNKLujvb+r+7EqZuu/zqZbuVyQe7
         ykf/uofn6Dwcyso82Dv1PMCPlLyfdk082C4qu91kyzoqubk82yHXOzYmNru2XXs7
         VVPuu4NnpTwIhYe82KmHu7NgbLs+c9c7BAs3PDa/6juCltY8n68AO9lOv7o4xqw7
         tYmpu1+XHrxbq/O7HNzQOz5H1jvczoW863vHu6d6nbs+ErS77FssvHsUFryayGc8
         rr2SOjG8FzqRbAI9cjIuPBbkMDvNQHE8COBBPEKW9rp/Fym6w520PIJs5jstN4O7
         BMuyOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgq4KLPGdbH7wuW427BjyQPO/8kjxs0TC8
         Q2MSuxHhOTw6RMM7tJe4ubrunzwVqte7cFEvPCMdizzs37m7i2+lu69fgDwZGEG7
         xQMVvGODkrxY4da7C5ETvM4AgzrILAk8EOB5PKhEHzzb+r+7EqZuu/zqZbuVyQe7
         8IiGu6yDVjyeHVe80LhKPN9nlTyiVys6Z81MvC5+qDzJVo87QSKTPNIiwDy63L48
         DyGtvKJy0zq5T8M7AJeoPLNgbLuAZJo8Z7uvu9w3eTyrq3U8j/WgvNWC1DxHexw8
         MQqIPPSanDxBa308z4Y7vBQ/XLw9Pfk8tT1fPKF+wblCnF08m5WtPDldazyvnhE8
         zl3NvG+7KjzIJrg8qEHmPJjfszysQBw7755qPPH5Ib2jdkg9VFbCuxkVUjvApTM8
         jVKGPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgSytTPHYcobt+/r+7df4MvMArILyiwBk8
         sVsGvC0EdTsFRJA73OxguxEWgjwrZcS7Y8XxO49eXDsNL4O6A3V+PEzDfzvapp27
         qOVfu9pPFbzyxHC7EGZGvD0/Mzxvhnk8LeqCOyUacTtjtxc9EqZuu/zqZbuVyQe7
         /zs0PBS8GrwJOyi8EAGjOx7ahDyFQcS7mjjMO2kmlzsECao7Y1LoO3S3wrtbbIG7
         cJKmO3FhHjz6ZcO6NF0OPLNgbLsMc8Y73rsvvNXtBzwItVs8HiUTvFyVijyZH0g8
         saFCPBRaoDsaAiU8GYQNvKNgT7xwhBo9fH8OO/u5ObuIrXo8OJHcPBpXWDw4DSQ8
         gAnou0imMzvNzS09pDf+PCOktjxP7lU8i5fGOyJgf7zFL/s8JOItO9SjzzuLGSQ7
         ffxRPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgeT65O4qtsbvN7Go6l3mTO/QNQTzwhYW8
         oI0qPKhqN7swjPA7PBiWO/l7E7wP3nO75yn9O+k3z7uLlvS7OijwO2PIUT1DMS28
         Jvr4u6a9ILxr4Dq8kJi+O+7aJrzEySu8dbIfu7gGt7lZBss8d8LGPPzqZbuVyQe7
         dfsJvIrT0Tzybi88F/InPIzOBzvGorU7iNqmuks0lDsAJ2g8SCt7PGkuPTzFDoc8
         kCG9vKHkX7yg33q8qvPJubNgbLs37f08FhyjOzq/gjz9hUs8RHBZu542pjv76lw8
         GVBEPLeI1Ts4ojI8I4VevP72KrwaKZ+87iAEuvu5ObsuaZs8OQwEPLuPUDxPqAk8
         cXWlud+IljsdDiY9FQ7cPH8Zs7lC2208CZOzO/MvsLrh7UY750wmPO5oWzzXjxA6
         4LVmuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXEgHPYD3t7siu7e8FsgKO/+XDjyLSQe9
         LrAkvJ/KOjw0kh083lD/u2tpLLy1dwm8zHwCu4LLurqRlz+85L0VvIfxSbwY63G8
         gbxKvIKUYzsmSiA9kJi+O+7aJrzhOee7yENMOrgGt7nb+r+7EqZuu/zqZbuVyQe7
         dfsJvJKA3zz5HbY88wWqukkehjt7rSq8yK82PP6CLDvVL+m7UayWupV4TzzWK348
         wbLtvM9IAD1gxp682pvsOrNgbLvafZk8Ed+qPLIgeLps21a8NHwnPN/qejviV3S8
         GmJTvPGIbLsBMS+79jiyu2CeyzqMXYe7hULiu6d6nbtNTCQ7QbXqu+2jK7xzmRK8
         euwhPBqX+jsUBhq8AN34u5X5hLuScQ08aB0YvOJ19zuW1YS7mRrUu43dSbu3wE47
         1jWuOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgKI81OyzctLui3WM7df4MvMArILyiwBk8
         2jySOwjfHbuMYwo76JGlOxzfO7wBjDO7P8t0O6TaEzp7OHu80wRavCdEdbwol1e8
         XX1JvNphNbxczU09euCqu/jvEjsqplM72bNsPFXeGrvb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxUobU8LCYAPLeYaDyoNIk7IDQ+u7ybXTsY3v+7A50HvHGEKrw9WSi8
         WZzkOwenqrvMxWu84RwgvLNgbLs4Eae7BxvmOonLEbzwJQg7ADLLu5LIATyIkig8
         bvdxPMtIXzwxNqk8zeTLvH5iU7z39Tu6mBeaOqaZpTsegM48vJawPCTbXzzSiFs6
         f4pIu8IqpDuLCCu8GzIIvCeFFbyllmk7M2i7O54bBbvupgY7yUPGOxcD0jtG6wa8
         Ls+kPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgM7bcO/kJFLx3F3k7df4MvMArILyiwBk8
         vS2JvD205Du8p627PTM5vMTERLw6m0e8GyJlvE3g1TyEABQ8uS69uyyENrwBjku8
         dSNQvE/gmrqWtK+7pgQ0PO7aJrxbsw+8yOvtu7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrySUpc8dWgnux7ahDxrCEi8v0CiO8vy17sfxYi7lexpu0J987uvbhC8
         dYRWPA1wTz3T0hu8HJsLvLNgbLsOBCq8Jf+GPN1WzTpwvl+86osDPPhZrrtA2pa7
         Dj31u2ijJrv9BuY6CpkBvBBtoTw86TQ78IX+u6d6nbsk1/k7zWVIPH2CfbvIk1+8
         nwr6O5AkrjogZLu7KtwJu/Mdm7vA3QE8DXZxvCUO2zt7nxS8OBcNu6/m77vEkyG8
         jKJLPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgjvxVudBtvbs4zM47df4MvMArILyiwBk8
         HF8sukMF17qtb/m6BEs0vGVGU7wTaDm8afqrvJtYGLuAp0o8Ou5Ju3ON5ruIyqC7
         7pflu+Ejgjx9nFw6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxpqVe8+NG2vB7ahDyY/XQ6Mh/euhNxCrb7bN+7oBD9u/zaP7wxJ2C8
         7mVqPBk3DrtefY68jbsQvLNgbLtlimy83NuOPCMW7Lu5gAM7/DFLvDYhgDwEFgA8
         VABiPJxHFjw3VG8896anvEeperzK40c81de3OqaZpTufvKA82PC3PBJ1QjzywBq7
         iR7Ouhp6zTqOg6S7TE8Qu2av87sma6A8/1f0O3wKGLxzTSY8LLMbPNa1PjyTNKO7
         y2HgPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgKOFbOxc8EbyQzNU7uP6ZPNro9zy8LWm8
         vcOJPFXGfTvdfc+6dHgKPTU23zeOccM7pc7YPFHBaLySlZS8bMedO1spgj3tVwO7
         1b1fvLo1lrzZ/Dm7v87ZvCE9tTzW5KY8/Ta4PIIf5DzZO008EqZuu+ub5juVyQe7
         BArbO7y3sTxY83w8pjzSPKH1pTzUtBM8mfniuwQ7JjwTOKA81yWgPDGnoTwfwN48
         KjD6vE4MgLwnBqS6vWA3PBuVrzy9R8g85+MHPcA2nzyhduk6cYN/vBRdmjx2Lv47
         MPhgPB344zuyekU8vA6JvGNCgrxwHoM8e1pZO6/QdTvMupM8ZtfLPMYzOjyCrrq7
         VYp4u9zV/zqqxJk7lp9cPNTuGjxl4Lc8Yu9XPNcy/7xYnio9j8Qyu6Y2GTzyxQ47
         NbYHPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg0KCgOi1pKLxcfCE8df4MvMArILyiwBk8
         cTBCPSdZzTs+pA28pP82vASXMrxOpDS8OgR2vPsRcLv4FCc7IHb3O6NDgbosfDu7
         9t8WOiQ53jvNcTW7U/ZEPIGO07tbsw+8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxOqq+8DQ7WvOd+DL3YJEk9U+rmO38CDrxTx4a8QTyWvPzaP7wxJ2C8
         7mVqPAUL6rvWTiK7NH4vvLNgbLtlimy8ROj/vByKAr0djIM8fwazO9pI0rtRq408
         0LShOZno5bvfCsi6NKhDO4rvC7vkFsg5KA0uu6d6nbvJBQo7G3Mqui88k7sN9yc9
         aNPRO7G6n7vlH4i8ZLCPvISpK7xfy/y8TQR5PHq/5ztoUyS8Hv7jPJXv/DuLGSQ7
         Q+jdOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgo5UkvGLjzrj+Kw88BjyQPOqRCD3yRmW7
         CN8AvBYCsLtIDYy7xVWdO0WZajzOunU8GhrcO90ZSDxNdIm8siRQvOrKDLrAktM7
         0VopvOFoOrydWCs8bwQhu9I2O7x0wG27dUiXPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         ETgbO4rT0TzILU28oQQXPPbMRbxk4ES826cfu2mXvrsFQdy7X1TBu//62bq2XXs7
         k64eu7KGLzyIWSu8B3DPu7NgbLuSbI475McePNTLD7ucaoW8p80+Og/s1rq4Cjm8
         /NcZvKeqg7t7xSI6MEZou6f9grpLmHS8UxYUvKd6nbvyw7g753+xO0XcnbuvK1y8
         EfbAuqABSrsTjZ+7jwn0u5TB/rvNDxQ8Y2OFvFPXNjtnri68+YYPvLEhy7tG6wa8
         /4ILPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgaD/cu/2qhLtiDSU8df4MvMArILyiwBk8
         VB86vCSlDDuqGsO7fkGIO4LYlrrPnRW65DzMO22e5DwZpGG8j1NEvLC1a7zStnq8
         RiRSvFBTYLsEi308LKfuu1afwztszoo8ytYqPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         ykf/uhS8GrzL7K08OFoaPNK9grutX1q8ub47Oyl2urvh1Vm77+Ynubeu/7veJNG7
         3LlTO+ki5zyXKF28clEfO7NgbLvShKe65b8hPDZsGTtBZXG8stVYu5btuLrkTkG8
         fYT6u53oUbwHylS8JpZTPM30Xzxqo0G8/drAufu5ObsjGEC8qMEKPOr9wbuR8lW8
         WcrHu2NGLzuiV/67stBRu38Zs7m0UkA8L6UcvPP/ojsIa/m7GKPNuxHDl7tQFGQ7
         ez2IOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgbqwLPCfbFryQQiA7l3mTO+/8kjxT+wK9
         8ARyvL7v8jvk/oK7YEmyu7lZwLsNlQi8zOZou/x74jr+Dme8QbtZvFR4TrwVZ2y8
         M7hfvIMFqbuN5jc9px2GO+7aJrxbsw+8JlIDPKhs0bvb+r+7EqZuu/zqZbuVyQe7
         dfsJvNvwET3vOb48T3ELOjZ9RzyxeV68nc/cO5979LoaOKy7hfkNu8/WQzujgR48
         7ieZvNJVXjuBcoa8OloBvLNgbLsKcWs8BqOsPG+qrTogOl+8lH4tO+cwSLkkV9+7
         6d8/ulnNSDsVsv87ZF5mvGUwTDuR11+8QchsOqd6nbs7u348AdNnPBotiToyvHy8
         //5uu9HBbjvTBxW8rT19u/Mdm7uFRhM8DZxVvKWWJzy0K5S7acAMuoQwRDqOhdi7
         AGBpPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgGce1umYOjrto1L07jzMWPeVyxTxkdYG8
         CPQDvCCfCDnuNkS78UUyPCCpD7reaTS7O3OVPOa4QDozTVq88+j7u+JFujrppSW8
         1xYivGtahryi1wc9GzWTvGdXgjzILAk8hSXZPJGK/Dvb+r+7EqZuu/zqZbuVyQe7
         ykf/uvUX1Ttlodo73OqYPLeYaDz+wTW8e9MwuYWTMbtkv/05IUbgO72xhDyZ7qo8
         eo6YvLYgsjsOaGC82Moou7NgbLvqwa08jHZ1PGdc9jsQbRi8m6B7O48DdLobJHo7
         p48BPAPySzwx3Yo8gwy2vOtbmroPkDK88JmUO6d6nbudALA8f1eVPM+zJjz9gmO8
         isKru47iszuR5167ns+mO3OqXbsasKM74I0jvPBeOzs1lOy7PdNPO1+SGDzLeAa7
         CPHuPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgauwKvD/zQrzkJ6M89UwEPN+t3jzq+we9
         OaS5u9JQ9zvM3F+8/HfoPAw8hDzsLp4813bQPJ5sXLw7i5U8UNW3PaTmULzRv4W8
         jtNwvCBupLzy44G7of1cvB9X7DuYzfq64qCxPAdEQDzaX405d8LGPPzqZbuVyQe7
         ETgbO4S7Gj3m07k8ryfjPESrtby/TMQ7jDjeO/rPibyfXsE8g0KPPFKBEjz8MnY8
         C763vBVvSbzmU728wzwJPLNgbLucpZY8EWP7PPGSmTyQ/nQ89ckKPAUBgrycp4c7
         RIh4OtLQubu7onu7wKwdOjrpDLyw99S8IfThO/u5ObuQDl27MDwSPHBXYLq6UPA8
         MTrWO8qSNbzm3Tw8rnuRO+LpBLx4+AU8Pozcu2nptjsi8AW8tbemu/S2Mjup3yQ9
         JBJIPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2L/JOZsNDbyySRA8df4MvMArILyiwBk8
         26+tu9TglTs7GLm73605vMCYXrwej0G8Oi2kvA4/XzrcSEY8Z3l3uwb5wbu8WRY7
         S+9ru+biFjz3UeC7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grzu0KC8ZUi9vMCPlLyNn/O7qjS0O6aq5buF1xm880I6vPzaP7wxJ2C8
         7mVqPAZ9K7zB1Ue8nUw9u7NgbLtlimy8jO8YOpwAPryvkji85/nWOyTu5LsmNDK8
         ILbGu1J0fLx8gpS8WHGkPIBFe7y7PNy8U0lhPBzHBT1qs6W84AxqPNRAALza30C8
         KJm+Owib1LsLivi66ALculo9G7tcv5k8xuvVu3GGtzsEhvK7CssuvIIr2LtqeYw8
         UrNaPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgDqc5uQxAD7weiBo8df4MvMArILyiwBk8
         +KSLuyzdkTvWJ8e7aHQAvGIxULwTEzm8iXIUvEjxD7wDmNO7nUkcvB9EN7w+Vje8
         iEwpvNtnqrvsoTY9wl4uPNI2O7zEySu8UU4RvKhs0bvb+r+7EqZuu+ub5juVyQe7
         ykf/uhS8Gryv9r48o44evPbMRbxHpuG7paGpO7Se1rt5aCO8QzC+u/zaP7wxJ2C8
         7mVqPHWGTbwmgXi8CuZ0PCy+xT1limy84pbFO+ycD7w2JS+8D7PBO72Lrbschi68
         VNGJu3wCObyf1U+8/Up8PAY8krwlXt285KBDPOv1GD3fM1G88fdAPKKAyrvm/ge8
         nNOVO1fxKLtzKSy8LKfWu916xDzHWwY7M70VvFaavju/dhi801f1u3fcLrs63mU6
         WUniuQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgF9l2PDjCTryqEOk5df4MvMArILyiwBk8
         YlcfvDbkVjxeDcS61CIevEMUKLwaFwW8WBBBvEjzVDw1WiQ8qEjuupALRryufi28
         81wpvERBC7pNeYE7Fm0dPNI2O7xbsw+8geKeu7S1CbzaX405EqZuu/zqZbuVyQe7
         7T/NuxS8GrwCALg7n5i+u0kehjv0f3E7JmBVPDRy9rvKB4o8Uc9nOzYmNrvCSu07
         2vz4u+fOtzwYXZK8OloBvLNgbLtnqi48fBWWPNyz5Du8+r47f+gqPHD4LbwlkKY7
         rTZxOvj4l7uJyVW67v3sumNEmzvV6sK7IdYvu6d6nbtuEYA7YHIzPMiqPTsgT9i5
         WupNPKr6HLxlPzQ8elaiOvhyCrwaaIs8prMNO5Ra7jtivQO7jMLMPHwPYTwB/Iy6
         DxLqOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVQL4uXTLErwsdiI8df4MvMArILyiwBk8
         FnfTuzdJojtiydO7BmeRu7YZOLzYnA+8wEKBO5t/Xrx/c3u8hFpcvGPIY7zJDXS8
         mNE6vEfxWbx7Noo96q0EO7aST7xbsw+8FIqEu5GK/Dvb+r+7EqZuu+ub5juVyQe7
         fDDEPBS8GrxvrMo8sNb9uitGBTygbeu7x9uvO9de67ud4fK7LEKGuvzaP7wxJ2C8
         7mVqPNvmhrxqLY68+d4iPLNgbLtlimy8WGTNPJjvrLv+UD688Z7ZOxWk67vBuiG8
         YPGnu61whLtit+u62+RIOdfpmrxnXYi8iC/SO6d6nbsSnwQ7m6WVPPR48buaNwq8
         JfqYO6bpMrvBvO27ZDoRulHv0Dwn04A8ulduvPTgAjws42e8o1zUu/hUebsUjIi7
         DVxcPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg4KEEO89YEbzXh/s7df4MvMArILyiwBk8
         AUk0vOyyyTvJ2K67/IeQOySICLzUKtq7CHUdPKanpztupZa8vo4AvHwtFLwYLGu8
         RVRFvM+ld7xkSy89SBo7vE7OMrtvhnk8bVtSPFXeGrvb+r+7EqZuu+ub5juVyQe7
         O97VPBS8Grw/jDE8iNEEPN9nlTzXxGS8wpLnOxiZ5LtUKSe8j7j0u0Q6GLxFCPG7
         IIPpOxa7CzuLe7y7XxsROrNgbLs4Eae7fHFMPMeFZbtp40a8SuD1O8GnxbuqDqS7
         XUA8u3tQirveYuW5qM5iu06CELuq0Ai8njHUO6d6nbvpER08MFGIPKDB2LriOoK8
         aiHpOyYzwbsQ2iy8YkIovMQLkLsO8Ms7p0BOvNSM6Duh/dS7dFaduSDSszruVec7
         gZhjPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg66fiu88aTzzW0PS7BgFHPV2lRz0278y8
         JE2HPNooT71mSQA99PISPVEMjT056DQ9nz8IPQQqcbycppy8ppk2vFuhPLxT+Gq8
         3M3TPd3rhjxfgzG81CQJvVNtCD1szoo8q3SkPIIf5Dzb+r+7uklEPvzqZbuVyQe7
         nEoOPUaMSjyIhMA8MjIBPdn0xLsERbg88DwPvaj/kjyyM+I8sb/HPF151Txnteo8
         9PgCvc71j7xijCq8AJeoPAQJEjy0zeA8PcSjPI8bwzxuicg8TFiuvJMh3TsKJ/M7
         msvkO3WRTzrLbH26sE7OujjOSLzSi5g6Ff6lOqP6Ybrzt3i6Aphju5sW5Dv2NRQ9
         tEwvO9tWOru2BIa65aTFu1BCsbugfDm8C+KEOZmzTr1HTtA860uYPEfvwjyDJIc8
         z31mOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgM7V9OhCeKLxrVSU8HPG+uv+XDjztcwe9
         304xPc7fxzsTYxW8KPaMu2HCxrsNg7C7idD7O8JIYbwYjIW8uiDQu0pq6bod3GE9
         eAMqPPIReLwbNEu8kJi+O4pfZDvhOee7h3oevE452jrb+r+7EqZuu/zqZbuVyQe7
         7T/Nu/D3Oj1zIsQ8qbMNPLIdWDj6zdo8JMeTO49DhbvAxQU9covBPLgN+jyU1cY8
         Jy6ZvCkASLx25wg9rc8KO7NgbLtdspM8jMecPEPzvTwH/gg88qTfuy1P6TtA5IM8
         KspvPKFRoTvv/Kg7FHmou/dZo7v75+O5XSSUOqd6nbsfWgI8/V52PFo2kzyUxYs8
         KkGMu7/G4zujUNo8tAd9PNsnxzu6jp08cWVHO0V8G7x/iFU8IY6VPLgKxTxu9Xg8
         Kiefuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgRZLpO/88LrxFG6k7u1crPOXMIT2B/Ai9
         gYT1ujH2HTwzaUq7MqUyPaDStjzc0CE6SrC9PB7/xbqD26q8XnFrvNHGf7xPt4u8
         0fNjvB0Rorx744Y9haNivPjvEjsqplM7IqADPahs0bvb+r+7EqZuu/zqZbuVyQe7
         ETgbO/D3Oj1Bn9A8uo/ePN9nlTwDjMw7UrJkPLPFrLsunS09FAP4PK3iAz2nKC09
         fjfnvNAktburdqa5pX0TPAQJEjx9UgM9XEJLPB4k+jx4KcU7S8P3OpcGlTscag89
         +r3ZPCkm/TxZ4xg9xTQMvWr+EryiN6A7n7UFPNJKhTsS6Aw9XeC/PJaN5TwCWw67
         xKIavACQ9Ds8DOk8hd2xPLm/GjuyYIc8/LIZPNlgHzw6hY27yscePZSozDwzo7e6
         eWQXPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg9+9OubfGFbx8viE8u1crPNro9zz2qga9
         w6XnOz30STsg8uS7aykAPYXgHbsOqoY7TY6MPAURcrzy45m8LNVWvBvbsjxxNWk9
         NnAdvCbPirzJ2VK8bjpAuu7aJrwODa+72bNsPLgGt7nb+r+7EqZuu/zqZbuVyQe7
         7T/Nu6KoED0kW8s8nmmmPGKDtjwDac86C2DLOyLKCrwMvtc8lbODPMKPyTss8qY8
         rr/xvBm6VrsA8LA9/tsVvLNgbLu1btg8aNX0PK+6pTwHDHK7+YDLO8aYCLwlg2k8
         coMGPAruALq+NkU8jMCKvGbKODxhG2g9QMvZuqd6nbuYipY8d9XRPCOLKTzbZR68
         mz8EPLudFbyAdzU7BEnVO2Re6DsqmlQ8kKsIPIfqpjuDJN+7OjbKPGFJljzzgvi7
         fg8XPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgX1zEO5O4ZrtuUbm6wmdfPeAHOz0hZgW9
         ZBmJPLyrE7wkooM8hWdoPfi3ID1IVCU93XQiPcfBfrwUjlS7EEoMPqeaarzl6Iu8
         exhsvIKyq7wjBlu8eu3nvD0/MzxL0lC5q3SkPLhNXT3b+r+7d8LGPPzqZbuVyQe7
         2lNDPcrPFzxqR8w8eUkQPcfG1rz3CMk8sH4YvDk0cTxGoek8bsOuPEjMqjwG6648
         tdXdvMdteLxt0py8CuZ0PAQJEjz92RQ9Bj3CPKlOnzwq1+Q8E3AHvN+PUDxoK747
         g9A4Ox/Xm7vGxYK7TvXNOVZFJ7xMIYG8JwkYu1N5kTr5DXK6njAYvBvCDruhcSE9
         LpuwO+EpVrvTpRC7cj4EvFo9G7vqgmW8lDuiOxr6v7ye1/E8FkALPLJPaTyLGSQ7
         id4UPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgpdNoPO0EKDzON728uP6ZPOqRCD2ZSvm8
         eYTYO6dSubylnQ4973DUO6NoWruHvqU7jYByPDjmR7zD2c08xuS2PTEPIbzSC4O8
         1KJcvAKxmLy6f1S8EGZGvD7hoDzILAk8XX4QPKhEHzzb+r+7EqZuu/zqZbuVyQe7
         YaFcOfNWxTyq1Kw89UeJPMfG1ryVxwc84Ae7vEbYCT2HZZE8JAalPI8rgzzFDoc8
         mEqavOEvhbxgiG+8CS6NO7NgbLsF6pI8L2ewPL0brDw+FaU88M10vPZLrTza6fc7
         SxMEPLy9nrtPrna7aKHVOYZ8Urzk6VK8ssHTOVN5kTp5i+G5Pq3punCeuDuFcuE8
         MGduukGDnzuP7vI8igdePCDfmju6C+47Co/GO8xb3Lwjdgw92EICvDx0Kzv46Ra8
         Han1uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/NM1PCRBKTwd9ae8df4MvMArILyiwBk8
         b5+AOoojn7xyy9U8dgzmu3TyOLxiYxy87szauyMMx7pLjJU8+VovPJ6LLjuuDsm7
         JU+CuzWSArxTo6m75I1bPO7aJrzEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Gryu9yy8Khsku3OxJLxym6K6XCyovCkm2zwaJAO8r/iLu/zaP7wxJ2C8
         7mVqPICr+LvNksK7/tsVvLNgbLtlimy8KmZ8vApnQzpr0+S7xUe5vAwk4zzkBAu8
         oTTwulJ0fLx8gpS8WHGkPOpsF7x2+Pu79xwzvKd6nbtqs6W8FKRSvBWDdDvrNjs6
         cifLvLzLAz2Ru0O8zWDGu4SpK7xB9WW8h+wgvATyMbw77Ds84npzu41kYTqOhdi7
         zQgjvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgaBTFO0reLbxWr8c7u1crPPQNQTzylcY7
         Ov4GPG0ZKzyFrjq7SyXbO0NN1jhFJgM85luIPNCiszuZg7i7s9neuliuCTszFd+7
         dqztuaqmnLthvqk7N4+NvLjWqrsGmcY6fyNRO1XeGruY60k9d8LGPFULkDzEFe09
         62CoPRgocDxFADS879BJPLBhJjwh+0k8OccmPNfc8TodV4w4gvWIPJJFtzsJZT48
         6yRFvEcOdDyEBIW8S567PXkG+T1e84w8eAzJO3TxNDxQ73E7HYd4O85vCTzFA4o8
         lrvrPChzGj1xz+I8IxmvvKK7LzttkJu86OeXPYfuFT35UKM87EnNOxGMyzzQnwQ8
         ImUOPEnnoTvU/QY8VKHCPPu6yj1ZB8s73bDKO+wg8jv+5MA7HMIKPBsLszxdLnY9
         GwWCOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgYmgEO1jGEbpTPpa6L8zKPF2lRz3aXqu8
         Aurgu63Vebvr9xI7FhjaO38nazwokDM8T6pQPBPNVLz/cHs7lE2dPSYp3buvtlq8
         Ts4/vCvhWbzz44u69AtMvEuzljzW5KY8BkNZumMhgTzb+r+7EqZuu+ub5juVyQe7
         BArbO/jf5Dyz1Rs8h7NkPLBhJjz2TjW8PSV8uwxUkLkmAJs65O4xPNkssTu8Vk48
         vT++vIEEPrwaY3+8L4E8PLNgbLucras8SuZJO5a2PjySvFq8ZogIvJh+nDsVvxi6
         SczEO0NR9LrvVg+7bIoGu2dPWbz6OE+8M9jqOqd6nbtF5JQ7m1cKPKoqBTwyaWO8
         SNMBvGzB7zsI+PW7xtIsOtl40ruYhSc8sQq6u+5Mgrs3KrK7NvAcu+hugzsko1M8
         bKo9Og==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgbVgGPM8kEbynUxo76BQbPd+t3jxCDly5
         vDRCu3hQATxJQUE5iWzIPB+PdjvGFSY8L5H/PC2ffbsb4V+8Ff4xvOyxELvhq+a7
         +gozvCF+KbyNZhk9kHKvvHi9wrrILAk8u1HmPDGf9DyPOv08EqZuu/zqZbuVyQe7
         gOAQPHD79Tv2kis8DbTmPGKDtjwGlxQ6KjqAO63BlzttsJ486XuUPHZSrDzTse48
         gnMDvYIc97sdCt662pvsOrNgbLuAOfI8DJXaPC2npjxT9bG712mHOX2lmTsgo2k8
         GcCHPEAzizyH/JE8i8HRvOjnELzq1As867MRPKd6nbuvkco82WWuPKo2kzyUi+u7
         6b1Eu0m3FjzQiOo8mlfTPK0VvDtOQ64804mHORIC2zuQJZu7sXFDvBnU4LvePhy8
         djbAPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgRb7hOUMAE7zR9BU8u1crPO/8kjzeUgW9
         LuL/O59iQzuvlMO7XS35PK3w77qZAMc7eSeRPDG8a7y8MZ+8clFevOS1i7mv4pk9
         pPvnuznpkbxtBEy8it43uAl/ErzhOee7AAM4PNKLujvb+r+7EqZuu/zqZbuVyQe7
         dfsJvMl9sDwERMc81OKsPGKDtjwP0TQ7l0DYO2FM57sNTq48MI2IPMKPyTuQNnI8
         peTvvMqbn7ycaMM9ioeturNgbLsRcqE8jASzPEPpozy88w+7A2mOOtjAObpb3YU8
         q72CPHFSgDy0yIw8Nh3fvEDSh7yWcEo9pzxePKd6nbuc7Lw829G+PLEVijxD0hK8
         LA8FPIc15Lsjs2G7v3gKPGpbijyMXzw8KrUHPPCPpjv5iOW7uGaaPAEHhTyQPSy8
         Rw4XPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgrj2KO0IEqruOh/Y6df4MvMArILyiwBk8
         2ZQOPK3VebvrHbw7svYFvM3KSLwuJDC8zQFxu0R03Dydsw66vgx3u24UBrzL5QO8
         FDfXu2OfsbsmzQi8hdUGPEpG/LvhOee7geKeu+ltj7vb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwllYc8jI/FutK9gruBT6s8USQ+O/p6g7yRxK48nUh9PF+lNzsOWd07
         9KeevEooqTtbtH88B5Fwu7NgbLvXLY48f6OzPItQlzzbMwA9ikzGO1fqsbyxumC7
         W9l3u+WA1LvY69+7IEmNO7HRvzvY1As8iXO/u6WupLr9vNm7Hyq2Oyzvmbv9AhE9
         Ap/WOzpyH7w1QSa76l86uyEU47trFqm7oPteO6Krs7iQgpS740fKOx9ITDvzgvi7
         AgOzPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQlImu7sCL7wafF08df4MvMArILyiwBk8
         y2oyPS5Urjvzk5m80uwivK7QKLwebA282n7Pu78XT7wqayS87FbuuZhy2TwQBcg8
         bhqhu0JTMbxAQCe83rgoPHi9wrpbsw+8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/NuxS8GrwWA348pZZFOzZ9Rzzel+o8kuMeO5pRZLwpgrc8nxl0PKfy4TviXUY8
         O8F0vO/uCryu+JM8JVBmu7NgbLtXd3A8DQKzPPcdjzzl2r88FnEbuJfVlbrb4QE8
         ZnYgPL14UjuzH5o7xxyFu+P6ery8Ahg9uT8sO6P6Ybqo8QQ8yoKWPGgmVjxs2xU9
         IJ26OxQjjryqZPO7FmkYu1BCsbtH3JI8Q/41usmSMzxL0KE6OllMPKVz+TsriLi7
         b/zDuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgs/ujOu1EKLyc+SA8df4MvMArILyiwBk8
         Amo6PeyyyTuf5gq8gaA2vIy+K7yUVym8idlyvHb4zDrcrRY8KRkgOoPf2LtrCVi7
         WX7Eu2Zj5TtF80i65I1bPO7aJrzEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grwq0mK8mdG6vHroZrwP9EA9ao/oO00dDbyJHYW8IwaSvPzaP7wxJ2C8
         7mVqPCwf3bv/Vxm74RwgvLNgbLtlimy8pQUAvdSD4byo4EU99OIJPAcpD7zfGa28
         J5yhvFJ0fLx8gpS8WHGkPOf8C7wFr5+7C709vKd6nbtqs6W8aNAevUxW4rytGCI9
         tLnTO+5JoLvVEYa8IUuMvD4OG7wBBve8FlNBPTdx+TuDjSC8XoOAvHTHjrz46Ra8
         ZMTkvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg0VaCPLaS2jvZBKq8X+fLu1j/bLu2DAm9
         svdBvEicG7oTz9Y7u/YAvEldozzQsOO7vvRTu6yJOryltE49hxkGPcXNgboTOQ28
         v1gtvOMLh7zAGUm86XvgO84AgzoODa+7W5PTu7S1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj1EvWs8tjQ+ubIdWDjecmq8/gsgOc/uujv46iq8Dp7cu1wa27sqM8G7
         g1nzu1XeFbypzTO8HJsLvLNgbLt3vN47EpbcutWBNbu815K85VkhO1rZXjswhza8
         whrOuyQfzrvJKI+7ailDuR5ja7s4GIO8YAEAvKd6nbvsHlk7tpbFu9Ezjrr92W28
         OhVVvNbA/zs+Xhm8nOcLvAiL3bvWFSw7qSp5vPCjNjzqZDU7oeBKvAzHQLyq6Ca8
         nBCkvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgFU6PujdGFbvtA1w76BQbPeVyxTzRHk28
         qMCDu8SDi7uV5uk5lneqPPC/nDyxD3c8HP3fPBeuZLzYS568gtFBvHlfBzwcp228
         1c7KPDj0XDx9eZY8saHcvD0/MzycWUE8nEMhPXKgsjyPOv08EqZuu/zqZbuVyQe7
         8IiGu8+xxzsxjoa7OhDFPIzOBzslERm7lmTVu/1ojzvJWUk8x7acPElEiTws8qY8
         MbLvvAw2cryl10m8xZSaOrNgbLvn6uE8eJdSPLpxpTwRYwU8DSr8u1yHJTugeQM8
         H4UiPKMnITqzH5o708/iu6jqaLwenXO8c0N0u/u5Obsjjjg8XWkOO6y8Njy8OIk8
         CfjKOfspQzuGr4E8g0eBPKInMDp+OpU8oN0QvPGHFrx61BY7iXiIO6hLHzxaL+O7
         b/HwOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgzjsKPRq1wrsl9Lm8df4MvMArILyiwBk8
         cOU1vKSDOTyt/Ps7/pQOvImDPrzRAhi8dm9JvAUeALv9c5w7MfAmPOFJsrrDrxk7
         XtnWObWXWjuTiRm8rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Gry1kF68gEH2u0kehjtwvGW8IoULPGCFzDt10Uq8G7E+vPzaP7wxJ2C8
         7mVqPDVgqrsDvyu8UT0lvLNgbLtlimy8HtE2vBgz47v3u5C8JfLNO3LkezszeVW8
         IAXyuxTm8bu7Y+O7MNaMOzY6/7uQwL67M6zsu6d6nbtlGd66AeiuuydOKbsSoXW8
         UHkIvPS35zuaXyy8SezIuw/8D7zoavg7WLJmvE7HWDzfSKQ7FONJvAdJVbzzgvi7
         ArqVvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/nnfO/KUErwoJ247df4MvMArILyiwBk8
         lKp8vD205DuMP5K7WuA8vHEeNLwig0q8XYOlvN6BNjtNX3o8WhRrOhefBLyCqKm7
         s6zyu8IPnjshi6G6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzuIw+8pPOVvDZ9RzyPBz686xOzO6scl7sjG2M6JoV+uyY3ADwyC4s8
         MX/GvDJjRT07C5i8jbsQvLNgbLtlTqI8+jh4PJv05zkba0G86mrtOlXhhruDUrm7
         STOau5OaTjuclNU7btNKvEOSDT1a8q+7KB6zuqd6nbujQSc8kl9RPPs4YLsCjFW8
         PSLhOmYghDpfGi+6pWefOqInMDoVBJQ8arZRvIl/2TsoU/C7FvfjOrGqmLo63mU6
         LViMPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgGcJQOqVk97uNJPA7p76WPd+t3jzfk868
         61XtuyLuijuiJ5S7qQ1RPOvYPTv7Sw88thn3PPZHMzooZpa8AHVPvECGUbzM1GO8
         CudcvFwOnrwk6WQ9SWIlvYpfZDsGcF08CGCcPWdDYTx+0TA9EqZuu/zqZbuVyQe7
         8IiGu41oDzkRGJc8ziOwPN9nlTy8gbC7nab0OroCy7oVOoI8+EGqPPJRHz2zw9o8
         n0BtvJB4fDtxDgi77SZ/PLNgbLslmJ48CAhHO6y8kjxddei7hwrNuw9fsTp112U8
         BnZzPDRDlTzHoXo8LTyEvLyODLzzg4I75zhcO6d6nbvhA4M8TLJ+O/hlgTylcim8
         R2w/vBcTvDtt1jE7HehJPAMBJjy+EaU7lpicO6I9fTtP/Vy7qyX6POeXvzw63mU6
         XcEQPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgm1ZUO1m+n7uAlhw7fQnBPO/8kjwT3ug3
         ygpyO38rJbvoFFg79rVjPH9+bbgYANo7od+iPOVic7xE+5G8f6ERvBGk+jyx33i8
         uDImvBTtdLzjFBQ9C5ETvLjWqrtL0lC54qCxPGMhgTzaX405EqZuu/zqZbuVyQe7
         dfsJvIkiEjx+DVm8wQapPN9nlTz+io26UU+pu1YyZzvH64o8Wve5PMWlBD0Zp/o8
         W/y5vKJRfbwNCVM8Ju2CO7NgbLv107E8WyQIPIKQnjwiX4y7Cyfuu4WtmDuZNYE8
         1F2fPEtd0TwKsqw8F+dvvDefYLxryDM8YKh7Oqd6nbsLmVI8L9ASPAAymTzNDVK8
         +nN/vIJU6ztLgvU6IlJGPIxJe7befr87j4m5O7kcrjoP/C+7MGhrO+D2CTzyxQ47
         6cwGPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgFd6Cu8bFIrxO/2Q8u1crPGgvFT096gi9
         T1qdup6l1DvvuTS8bcgFPLe3nTyqitk8JKPXO+UbZbxMlYa8CtE/vDP557vYNKE9
         OhgkvKCThbyZ21S8mw/Yu4GO07vhOee78n3zPLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu4HdLD31mco83v4yPGKDtjxc8y87d4HKO+Qg8rsLiI48xMomPJfwLTxnteo8
         RLc0vdv6hzwnyEU94RwgvLNgbLu5pTw9BLgAPRqObjwznXq7ebvIO+AO/bvQTm88
         pQfyO4qJtDwgTA49WH0kvTliGj1GSNQ8HoEruad6nbvSyTg9VzS6PEWGKzzgZii8
         zXwdPEopTrztmoU83EZDPJvAErziAsU8+7mgPLeYqjtUKa24zkMlPYnvvjyFPxS8
         82QRPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgAnCFu2Ed2rtWFy08XYS6O+qDczzmSgS9
         v/9fu8W/eLnkWMi7PZ/Fu601MbyTRBG8Umszu0nHGz1yeyW8k9I6vDGOabyDjWe8
         WVBivPH7L7wbq7E7+hIjPNI2O7zEySu87jq5u+ltj7vb+r+7EqZuu/zqZbuVyQe7
         7T/Nu5KA3zx9m8M8bEssO2KDtjylpgm8s5IdO58zursz+R+8ziE0vBYeN7mrdb07
         cFmovOH6yTzi+U28UT0lvLNgbLukQ5U8H4yBPDUsFbyWK0S8SG3dO31KEbzlrAY6
         Uw6nuc7gPLs244c6yWckvAk3LT0PEVi7osZyu6d6nbsmAvg72OSwPCLo7DrDuCq8
         GYkQOy27E7ujJRG8RvF7vISpK7w45zc7hPkBvC0QKTsxMN27csKMu98XObvePhy8
         Fq3hPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgKsANupEXELzniyA8FsgKO/QNQTzlsge9
         RdfCuzfMmDs4+c+7PvHSux1wSryCQya8HJeeuwxG97uvrhu8A44dvIMZTbwW2Em8
         LnY/vPakJbzgo0496XvgO9I2O7xbsw+8T2NUu7S1Cbzb+r+7EqZuu+ub5juVyQe7
         BArbO9bSCD0yicI88ckyvPbMRbxPthi8GvnMO7YvHbzXwg68oo0XvBeYwbpDkp07
         gLxSvJC1KrxJO4I7mo7/urNgbLvCk0A8SYyFPGvvILwMCl28RxDquvKiPLufcza8
         nOwMvJ9v/7s3gKC7OnQyO+SYhruaSBS8R/tUOqd6nbvoxwy3opg3PIKxA7xi6/e7
         mgAuO3AWy7pGTim8pya5uxhuaDy2ewM8z4yFvN1kBjys/H687ECJu5q78rtaL+O7
         QPdsPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg9SzBO2ixNLzlhtk7uP6ZPOo3rDxq0/a8
         lxhovLksDTxAsNC7E4oPu1sLErzoPos7KrsMPHB2eLz8FGq7YSWqPbhHojyBDVa8
         XN1ZvGtUp7y4/0m8KWKQvA1TOz0GcF08c/PRO7gGt7nb+r+7EqZuu/zqZbuVyQe7
         YaFcOTK0bTx4up88KDgHPAU5xry833O8pVkYPGWwt7srC367urdxu1KBEjxS+Z48
         x9XXvLj2abx15Ye8OloBvLNgbLu6Dag84WKwPPDAYDpfaXy8ym0pPCss5Lrv0lq8
         3dBJvLKCbjq/5bI7vzkevE6EMrxLhpW8uT8sO/u5ObsBAhc8dLa6Oz+jK7xLcVK8
         ayjQO+iBA7x8Rz27J+aVuhWGR7vQW808aDWEvAqaQjxVEHM6vnVxvOGuvLyQPSy8
         1BOKvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgghYNPUMSqLt57cW8df4MvMArILyiwBk8
         hXRNvGndNTy+ELg7yFo5vFLzMLxrhz28TVKlvP0alrg2tKs70AU0Oyrx4LuuBRW7
         Hw4VvCKHVzxkrrm5rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grysf2a8GpWivIIdpbySrm+8oY9OPJaQsDtVw4O8txHGvPzaP7wxJ2C8
         7mVqPGKG0bvKzRc7NH4vvLNgbLtlimy8uzirvN+xvLzh44a8tHFXPAoxlTsQlJe8
         j16/vPhBnrvkZZC7OTh+O+yaILzxxOk7hULiu6d6nbsIJKm76UCcvNRCuLySqEy8
         UQIGPCxf8DpqYcy7NW+7ODZM3TsURXo8jp52vBjeVjwbfGM7Q26EvEA52ryQPSy8
         9+XPvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgSoUQPVUkuLtwkMe8df4MvMArILyiwBk8
         AHxgvEqNKjymATs7gVArvP3YJbxdyUO8Ytx7vAYVGbzGmZY8r9YsPRz84bppUnW7
         6m8dvKHl5rsvciu8G0JQPNI2O7zhOee7Kv9FvKhs0bvb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Gry4xWs823ZKvLIdWDgIVVK8RlglPGIWTTqKcim8gWxxvPzaP7wxJ2C8
         7mVqPMeBWrzmzKy7NH4vvLNgbLtlimy81uUbPMXJMbycwZC8USM5PCyxaDqR5428
         rwOzvFJ0fLx8gpS8WHGkPG5bIbw4mqi7/qMcvKd6nbtqs6W8nc8MvMB9mbw+In68
         eTw3POOIwjt2jYK8dPvEvISpK7xufF28yuzvuy/8zTtxuM677comvKR4a7z6HzG7
         spAvOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgmEmdPOYBWLyncCS7df4MvMArILyiwBk8
         TJklvPPFaDxi7V84KaI6vFKoM7zwF0W8CNWnvOlLyzljoo88U+evu79gS7qkcyW7
         fBLuu8cRlDtImHW7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwXiZm8+NG2vEkehju3j0O8psF1PIy2Dbnxz1e8yGV6vM6QLbwWUjC8
         euXlOzIbNTyabl28/tsVvLNgbLs4Eae7nB0YPLi8fLyBHWi8HN88PGEYvzoPIze8
         vsPnu6rcd7uhFkq7hngTu4B4ZDvQZqu8ssHTOad6nbvXG087FggNPLtM5LvL4Ue8
         WI5oPJgvJDuMLDK8TtM8vDed6Lsoqdk7uo9LvDrdeDyOELq6N5BLvKY/gLwSlRG8
         NgE9ug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVkOmO52RYbucjzm69UwEPP+XDjymQQu8
         +uUkvAJRhzqiPPk4god1OfcavzusZlm7d5nxO1ilo7pYZMw78SlGu8KUlDzmuQ28
         jCEaPF/hArzbAee7Qiy2u47nmjucWUE8pnIcO5GK/DvaX405EqZuu/zqZbuVyQe7
         ykf/uv8YaDw0nTC8XTQXPB7ahDyVBUa8YzbcOnz8lbo9sa66o8MgPI9V+jvCSu07
         UtvNuv1GxTsD5zO72Moou7NgbLt3RXk8CNwBOfriLzwxdg67NqOCu0ZCkztGgUo8
         9FCAPBQrKDy70zg8+mxbvAC8Arx5g8Q8WjkvO6P6YbqKEGw8fDFqPMcXhjznsAG8
         13A+u9eEQDv9kpg8viWkPOx3IDzWBQ28B6znOtthJbtx0qk78ACGPNeinjyNB5I7
         BTelPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgTpsTPAIoprojpNG7df4MvMArILyiwBk8
         WO8zvPwWuTnzzCo79FIPvDlGEzwHMdC7cW16u66k/bstuXw8Z2bSPPxJ5jkTo+q7
         8cNsOa2yJbz2B2m7wl4uPAl/ErzhOee7vqYrvFXeGrvb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzFSUC8WuYbux7ahDwbVVe8FcmoO783OTpb/i+8J1NBu/zaP7wxJ2C8
         7mVqPHWopzuQIRu8XJaXuLNgbLtlimy8dGnSu68sIbt2cwG8+Ye3O0umVDsl/yA8
         ASMjPB9IdTsNPAw8fEBpvG1izrtAv5U8A/Ygu6d6nbskd1s8lpRWPATOJDywpES8
         fSd8u1fmDzySy4C714K5O4ZchDoCm4o76Gppu0UzIzwSmo27YjI2PCOBJzzFGnG7
         lHipPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgVBiHvCNnijtdxh489UwEPOVyxTzANAi9
         51tYvLlUH7sJc527xgnyucFBwTxa6Sg86nxFPIw7Dz3oFVe8NmBDvNzxbrwssnS8
         OPlbvBisiby3XHY8dBi1vOr03TwqplM7j/gdPbS1Cbzb+r+7EqZuu/zqZbuVyQe7
         8IiGu02dCj3Rwbc8GXEkPLIdWDgEyQm8A+cnur9vrbsSzbk88dFWPCdTD7qPoI07
         fJQ2vNAWLDz5e7K8ueqRu7NgbLvg4A08xkGhPNZ6cDx/g0U6kYXkuydyB7prOQM8
         RRrfO/mKpLubUDG7jB0vu/JDuTre/Ze851Rjuqd6nbsSBEc7HJ6uOu14BDybGkc8
         rochOl8U4rpSHTk9GhKoPFo9G7sGKp48EVsfvN729rqqkNa7/N+EumwHxzuIWMc7
         kmwuPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgIrIYutL9crz4DIU8GoStPN+t3jwcEOO5
         VR0+O6uxlzziP5K8a8IcPRrcGj3L1Lg8VrvjPPjnZbtloai82TVhvPmqcbzQPS49
         7bnLuxDTkbxfwVM8GzWTvPAegrtL0lC5WMwQPSIgwzwj0pg8EqZuu/zqZbuVyQe7
         7T/Nuz5CizzshnC8iQzsPDZ9RzxL4IY81FBEPGeSXruJ/cU8nzCZPGe/Gj0A0so8
         6HXku+IO8bhixcc8AoWRPLNgbLsKjGU8viEFvLmZjjyIQd47B0pwO4Q9KTpqp/c8
         c9rUPOny+Dwy6OU8nhC2vDVeNrrdkJ87jDIwPFN5kTpBNro8+8sJPKX21zyGGZY7
         K4b7uuPXiTu7MgU9OVzZPEeAczwbifw79Xy0PA7oHjwPCDs5Vl0uPJddajxasZw7
         W/KHPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgLDhZu9C/FbwqnE08u1crPOVyxTyZogW9
         2A+nORUyQTtAcBm8lKt7PNsaEDq2UCM7lYemPAtjdrxZo6C8lyNcvJNa1DxY/2Q9
         BWgcvCcRmrwG8VS86UiUu+7aJrzhOee7M2PFPE452jrb+r+7EqZuu/zqZbuVyQe7
         dfsJvIfn6DwrA8k8Se2hPGKDtjylBKA7SuDpO3yiwrsFMms8YhOWPMKPyTvFDoc8
         RUzwvE/IdjugLZ49AISEurNgbLuR1788IaLdPID0pjzena85bIDRO0Zyy7t3jEQ8
         wt0RPH+IDLqKCgY8k2hnvIbB0zzHujA9SmSSuqd6nbvJm1M8c73SPIUCLDxlsR68
         C20MPLxg17sK0YW6dfAKPCMymDx/o6c8GPPYPAeh1TvdZgU6kkrBPMLRvjwsQAy8
         qfYVPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgykwxPDYfHjyRGqC8klHePO/8kjxfAJS8
         qXACPNT0nrwYmAo9l3HdOywqID4U5uk8IXylPCQfa7zrTGC8rc+gPIi9DD0Kj5g6
         4GqUO2O0MryFfxO8Zbwfvdwi6DyptSc9j/gdPSIgwzzXptE7EqZuu+ub5juVyQe7
         /zs0PI0Y6DvTku07fcSoPFNVyDua/IA8u27UvBV/cDxpSrw8xP36PMEXUD0aPhU9
         6SigvACCG7zG73Q8PBWUPBuVrzxDops8KZALPC9e5Dx1x9s7vCiRvPzBCjyPx5s8
         /Ji1PFkhuTwXoIk8eZ9ovJ5WR7vBb/27gIKPPHxqEzxUTUs87kPDOzpitzyUA7k8
         KNz+O9UK17zubPY8XiFyPEXp3brHd488ST6cOsfCeL0tbQA9RFpMPGlu0zy99mg8
         kS5IvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgzSPyOkXIDLxlz/Y7u1crPOVyxTzTQAa9
         UHRAPImKIjsxSmG79sERPRAL0zl2TgQ80YunPC9UM7wmiYa8WtEqvJcKTbyim368
         U4BVvL/ZdryK64Q908PMu4GO07sODa+7dUiXPAdEQDzXptE7EqZuu/zqZbuVyQe7
         7T/Nu4fn6Dw8Vr88D4S9PDZ9Rzwzp+47oP8kO+aZRrt3Rro89KRnPDmxkjtwSF48
         Wm6svEDRPLyZT5q8clEfO7NgbLucSJE8gk5PPBNSgTzURlw7VV20uzEnOjwIDb08
         RCnFPLNCyzwsLLs8uIzHvIs+RLxnoJO7mfRqPKd6nbu1Eas8TGL3O7iHwzwNVSi7
         F6CAu0cplTvn6M883teiPKfcDzzaT4w8dhgEPNUHdTt/Q7a7Q0HwO4+UbzsiZ9C4
         h7PaOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAguejWO5z+AbzmdTY7ppn7PNro9zw02Z+7
         h99XPDlDtTswbtk7GTphPT5oDz0pnWA9QkIGPWLrLDxf1ZI8nTwtOqRJKDwHqmy8
         LKwLvKsRPLytu+a7q50RvS8Pqzx0qhk9bVtSPLhNXT1jtxc9OvyjPfzqZbuVyQe7
         +ovnPKbWSDwlVq87uFkBPbeYaDyR20k8IXkJu0LduTsOIQQ9DZDlPPIVMD0xTgM9
         35QYvK3DN7ySGM27bsnEPBuVrzyIi2o8lnM/uoBbzjz9OK08ozwivO2U5DuAqAU8
         bgRnPI9dhjzFmVE8uRkGvKhePrzasgQ9vbUuPFA35js1/xU8CuCVPHhSRzxT0gQ9
         LXsqO2dNg7xBMaM7ov7IO6InMDo5xdM8kzajOhcC57jne5g8ZhwPPEZmuTyXcew8
         RQA6OQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgTLWsPIfgVLxD4Y27df4MvMArILyiwBk8
         +XOEuxmtkjzJyIo7H+rpu1/SWbrsnRK7J2/+u0UCbzvjXj04sjJHOyZJRrx97SU7
         i+QnurQxjDv42J26MscXPLaST7xbsw+87jq5u7S1Cbwj0pg8EqZuu/zqZbuVyQe7
         7T/NuxS8GrxLnyG8LyVoOx7ahDyMYHo7P2g9PPf6mTu1/Sw82sEbPAmqWzxaZ807
         I/KKuf3ofjkVJyQ8y/Hju7NgbLtLzkw7EcZpvI6kaDzI5ZI8ecprvA9CmTwXoo87
         w2cwPEFcvTso2rc7nzILu2LFhrzqNTI90uxSO1N5kTpFMeY7SmOzPAQTSTxY3PI8
         VBU3OwzQJLyKaWA8vXR0PMQLkLvIoSU8WGYEPA6ClLzPxQs9oDEDuydTAjstN4O7
         pLZKPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/Yc1PLxoCrxf8BG6NlIRPeo3rDxgCRK8
         ntAOPAR7FjyOjg48fGwMPftVXj3pB+U8sxn2PBf0JruVwfG6opfGu47qOTqzfvO7
         ew0mvMOdors07qw8KWKQvHSHCjwGmcY6WbKQPCEPEz3aX405EqZuu/zqZbuVyQe7
         gOAQPF9tsjtg65676Rj6PB7ahDwCPvA7LWHou2ncczyngrQ86TnoPCHYID0Zp/o8
         w+imvA4eGLzDtPW74teyPOB1kj1s5aI8bN72OmJ83Dzyd588YL2WvAK1uDwJaEY7
         leNpPPzxhDxXmCw8ghHtuxqTtLxYjRc9WrT/OyUIVDyA/TU8iH60PI7HVzxJv+c8
         mbcFvNnTrLs78DI8TQ6RPOx3IDw0ucg8B2tFPNt0pLxF6h09qJOuu5U+iztPlp06
         XxNAPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXYxnPDH7KrxpUIy6I4/hO9ro9zw/ufG8
         7DFuu69yQDzLGxA7aPdduxZTLTwRkuW6P3IzPIJFRbwmAHe8Nf7AukVg5jyvczc8
         fDxfPKFAGbz09Am8vFdXvCGbRzwL8LQ8JlIDPFXeGrvaX405d8LGPPzqZbuVyQe7
         fZdXPPD3Oj0DmoI8LdfzO99nlTzq3zs7lAyHuxsSmzygDVY8i22UPAsiOjwMBJM8
         L2ePvLEJc7zXs4w8IUSHPLNgbLulFf48NmuIO6Y/kTwoGeE7qXiOvB0J9TzUw148
         +OOePKUKgzyuumU8Csg5vCz0hbxHaN48mT02PDH8zTsl0IY8ycOMPHqxljyjsUu6
         j5YMPCNxBDzobEw90iQWPa9ouTysGgM8rmaBPNFQLL3KD1U9UBDouwsDDjshrNw7
         RjK3PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgzVyXuzqIhzvOEty5u1crPNro9zy9Yge9
         vhUHOnbCmrx84ww8MGNWPQtt6jwiZKE826QCPc93eLyxTpq8hA0vvJAKN7yN+6M9
         n/tyuuE6mbwjdEy8t4IkvHSHCjwGmcY67jq5u9GOIz3b+r+7EqZuu1ULkDyVyQe7
         PSePPKKoED16xso8fMD+PESrtbx2y0s8J3FSvNb9gjv0Xog8CT4aPFHDHbtaZ807
         8TdxvDn5fbztqzw9ueqRu7NgbLsefY48tfYgPLkPLjy1Z448XrYbvCxvEjsyDy+7
         eQiyu/oCI7y7Y+O7MHyXO2wsVbzzzzE7XVMzvKd6nbsN9Iq7hnEnvNitA7whFB49
         BfbMO8kDmbsAOFW8axBLvFWXILy6tbO8aXNkvOO2n7wm0q87GtLyu3UUj7tG6wa8
         y5yPuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgyEk1uy0m9rsOlCk8df4MvMArILyiwBk8
         ExKfuyafHzsJr8u7ZvAIvCBkELwkEyO7kz+furGvoDs1Y1W8pY5cvIOia7yD3XW8
         whdevN/EMbyrlTs9hdUGPEpG/LvEySu8NgPWurS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grxe18o8sd9+O6H1pTyzDka8KrDpOwfwCbzhiRy8xc6ou/zaP7wxJ2C8
         7mVqPImleDydcKm8q3oGvLNgbLtlimy8pEgVPRIbfDoWdA68Qc22O8Aib7s7qY47
         cuoMN8ak6LsIaaq7d+umO6KhJjzfBHq8NzYFvKd6nbu512y7pe+dPO5Onzs2Dkq8
         kXHOOwvijLvwxye8Zdz9u/hyCryB8Lg8ukEvuQiy5TuVDJG74xZHPM+aKjyFPxS8
         JUysPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgrRK6Own0qLuEJRs6QPYfPWgvFT0xZgi9
         iJJMPIaQersKMw48FUgtPIPeGTzCVpQ8DOTSPB4hdbxe1pe8rDJWvADLOT0HEiU9
         2oVVvMzCoLxCmFK8+uB+vPjvEjt0wG27WMwQPahs0bvaX405EqZuu/zqZbuVyQe7
         /zs0PFy+NzwAi8w8NOKbPKH1pTxZLrU7IU3auEWpyToZiVk8/3SqPH6CGz0kHDs9
         flcUvQvHnbwe7fY8y6+hO7NgbLszOuE8N9HOPOf6mzz7R8e57MPZu9N0tjtqK0g8
         WGOIPDOltzyEi7c8LXjIvK07j7zOZFc87VPGO6d6nbsgOs48g+ODPAJwgjzbHA46
         G56CuweV5Ts0I7Y8FKO3PI83RzzhjxI8ulmIO7AEbDuuc+67bKoBvDiB+7uQPSy8
         IBwiPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgvD5zOqdG4bul9tQ7df4MvMArILyiwBk8
         Zxq4uSjN5znM/ym7qC8yvLoIVrxW7ja8CqaFvA+fJjtbhy08feKWu7nI8LuGdlq7
         DtSgOmf9fTvxJaa6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grxlwom6zlMsvGKDtjz6uwU79912O10UlLttcTc8GEYiOzYmNrujgR48
         yNjvuyI7+DuC0As94RwgvLNgbLv3el48seXsPIHM4Tt96JW7u2GgO3jfwLvyS5g7
         FwJUOtyB0bqeuEk7uVznOpD8uTxeUt46SmSSuqd6nbsYHFk7I+miPFDAPTtFTJa7
         0o9LO7fzQLvaaSC8kAAKu6InMDpPeck89GtqPFsCbTv5k9i59EhXPTLfxjzePhy8
         AKsPPQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgTb7BOLGxD7xyNRc8df4MvMArILyiwBk8
         1ztsu/E2jjuiY8K7jAc3vHxqUbxW7zu8kNymvF7vcbvotBY8mQOptx0vtLvhx2Q6
         mG7du/bgtjxOZ+q7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grzcj6q8gxjQvCURxzw2V5S7WBWUO+HOurt+/Ie8wI3ZvPzaP7wxJ2C8
         7mVqPErvcbvC3MO6NH4vvLNgbLtlimy8oq8CvcUUA70fHw68rNKxOxdsuLuOdUu8
         K9RxvG9s1TvmLUE8xYCnvIbk0zymEMo7oW55uqd6nbu8gH08veIpuy8ZlbzF9sS7
         CG9+OzuLEbsfrYm8CQHXvISpK7z/WPG896+iuzYEnDsVruS7T8KEvIEZ3LyQPSy8
         Pu4KvQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgupkNPafvsLvgdMS8df4MvMArILyiwBk8
         Mw5YvHzBMDxFinc7W8M0vNGULLys3UG8uPqgvO4mh7tJXKY7z+PQu5DC6ruXAQ07
         s55OO6zazzxt0fi7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryRIYS83tiavIIdpbzq+G+8oJFRPBqvqztanIm8GLrevPzaP7wxJ2C8
         7mVqPH3svrvdlXo7NH4vvLNgbLtlimy8HEvivIvV4Ly8uoq8LypVPMmXhzsUk5a8
         5iG9vAlAT7s8IkW7qwI1ugGRNLshWNi61i8IvKd6nbsvW3G73itsvO1us7wvU2q8
         Pf0uPNKTlzsDYkK8f++JvPhyCryTrBE6mV5zvATSVjz4L4E7qOKEvKk83byQPSy8
         F7q9vA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgZIDbOKKkDrya6xU8df4MvMArILyiwBk8
         LgTGuxn5ljt60L67Udw4vAGpPbxkBEe8kka4vJcQabts2pU86op1uzZWobt9PCW7
         Wsbfu3LtWzyii0e7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrywlKi8GYHBvMCPlLxK0hO8rkjAO1YpCLyYtzG8cSNfvPzaP7wxJ2C8
         7mVqPFOUBLyeLz884RwgvLNgbLtlimy838gvvKC4dLy0wj+82PLYO47P8rtb60a8
         iIUpvEFcvTuvq4Q85nCPvHi/2rvKYUE7j/lMO6d6nbvljJ088RDOOxJlSbwwFAC8
         A7KTO8T9IrvqgVu8c2yGvChRczuzobO7m7KHvGUqADyzJXW8kRMkvOOrC7yOhdi7
         2uVOPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+xoOPVFLurtm18K8df4MvMArILyiwBk8
         KURevBnWLTz7oUI7kWMxvFdqJ7wliUy8xz2wvJ5/CbpAEa88Gv87OwCyOzriksG6
         NFg5vKki/Lrdw7m7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwiKC28sMOXvP8BhLxZLH68Ksk7PHSfWTtqHIa8CBzjvPzaP7wxJ2C8
         7mVqPDy/9rpwTpC6NH4vvLNgbLtlimy8OrDJvC4v2LyCV6C8l0xnPFqSqjuTxri8
         a40DvVJ0fLx8gpS8WHGkPGJuibt0TUa7BopVvKd6nbtqs6W8aEQZveD99byYqnW8
         9xE4PLNy6TsbmYq8wd/ovISpK7w0uN+8EVKRvNDNMTwfP+S6lg6BvPbyyLyQPSy8
         ihqtvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg18R1O2FYLrywOwQ89UwEPPQNQTyaNAe9
         C2esPAA/ITxqRKa77ncuPJqWnbvVtC08uYmpPFkYMzsfR528j7RmvEUDZbzmzG+8
         CSITvOH1YD3x5jw8rMypvPjvEjtL0lC52PPPt3KgsjzaX405EqZuu0UAkD2VyQe7
         OqO1PetIlDxKoYo8BwZzPHroZrygL7g8rQQ1PA3rbrv2iLk7Ff+7PKScvjwG6648
         9OgZvUdUvTp/68m8doq9PSy+xT1haJ48jDz1PD1YgDydNsk8SIg9PPnWP7yZDJI6
         BeNOPLrGfDz9u6Y88KXtvMo2bjtvg8C8vCc8Pe2Uiz2gv8E8t3YDPd/AMzzFaqc8
         8BkkPCvp1LtX/xo8H03JPOWGlz0kQws94q6jPKz6QjxM6eG7I+9oPGUH3TzYZ7Q9
         EI3JPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgs9aUu/7F3DmEjmI7u1crPNro9zwqYge9
         2S1qu0KgILziirM61haUPHV0jzwN7iE8KMtQPPZna7xJm5e8mRuDu2AZqz3RCTC7
         U9BBvMmbl7yWO0m8WEyNus4AgzqYzfq6mIPPOmdDYTzb+r+7EqZuu/zqZbuVyQe7
         dfsJvKKoED3kIcY8B9eCPLIdWDgs3Nu6sNYRu2x+DLvnsOA7RbjqO2qmGzwm2cI8
         fMW9vH65m7u6jDE7VrPKOwQJEjzXeAE9To+IPN4oFDxN/Sq7NRRoua2oIrtoync6
         ADXzO9qBOzzNS5I8i9uuvNoyYzygMcK8VTf9PCUIVDxZCZ48BbKYPBj79juVYh48
         YiXlO4wscbt3B2K7cp6aOsd/oDzwz5k8sySOvKJAu7v+gta6ChBJvN40E7yQPSy8
         J+IYvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgIQcnOyxELLwY8hI8Go4tuxREuDsPBQe9
         t8c7vHDi/TtlBtS7LJgRO5PFHrwgn406WQH+O9oBVz3UoBq8RTA3vBpbSbzuDYC8
         HIlYvCermbz+1ue7Te9tvEuzljzW5KY8JlIDPFXeGrvb+r+7EqZuu/zqZbuVyQe7
         PSePPPD3Oj16JKo8PZFAPLeYaDwaACK8kS8PPBTLBbzoOlO7ptihO60avbl9eiY8
         vfLOvNF0Bj20vE+7a/8nPLNgbLvvUgY97r6iPOpgozsO9zi8dSMuO0wsXbsOM306
         9OshPA9Zczv5YRc8SHVsvELccDzJoF08pWRyPKP6Ybr2TXQ8Kg78O2vqLTxGZG+8
         gz4jPBissTu6/s67pMS9O/Mdm7u22oi7vw0avF9iFDx9EGW8Y8mROylBJTyHqfw7
         1thJPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgAM0eO0U27bu6hbc7uP6ZPNro9zwV5QS9
         RuaUO0Rc4DqL/LC66Z01PVOoRjwzso47KLHoPIMXIbzFTDG8/9zDPe9SoDsltIS8
         kdFgvN3Epbzt/ve7yCakvAaZyTwL8LQ82PPPt1hOPD3b+r+7d8LGPPzqZbuVyQe7
         BArbO7y3sTzAgas8rcbrPLeYaDw+H8k7XBLDOTdoibitxFs8uniNPOBPBjwvbDY8
         FeR5vDGuzzvM3Ji8zVkdPQQJEjzH+F88O8o1PHfxiDz/+hg7kPBeO/agWLpv11g7
         HmY8PNqBOzyvq4Q8N3yNvGecBTw2Dai888d/PKP6Ybre2Y48u4uNPFaKQjzWNl28
         LMNZvA072zvd+eC6Ce1WO9l40rvOzI67oLWBPNikXzy+0SK8xs/SPIGJ7zx5iDs9
         NiYkPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgPv+cPGTiErwQ8+O73XAMPeo3rDzb9xe8
         4EAJvCTFNDx5Ek47CqnTO4fPobqjRyM8zfqjPOFDErxAKgq8+ShdPWnm5DuRAyG8
         oibWutewMbzsN6y7OzUovUyEDT2y7W09TvnLPIIf5DxZBss8EqZuu/zqZbuVyQe7
         /dSgPN76vzs3vJA4CyGCPLBhJjzxouy77JCuO1vmf7t3B5a6cIRLPCFHQzwkOm48
         xruCvFJTNTsSfz+8i5rRPLNgbLs3log8bHHZu8R8LjyUfAg7AH6huz+39Lur2mk8
         7YWqPAiKnjxg9IA82PqTvBbKfLvegTq85xffPPz3STsmEJg8O5yxuI65kTwg56m7
         PIjhO7jvMby+rx27TlIxPIVxFT11pZG8c2osvAOchzpH/EK7MgBFuzJBTTyAdbw8
         2Slwug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgwYa9u8hspLvrsyg89dbxPN+t3jyuuZm8
         do9JPI5rM7zM/ym7vTE+Pd6nMT13ejQ9OP38PMp+VbzK36S8cvxjvHmRK7yb3og7
         rJHVPLk3ID3dzfQ6DQiWvAX3WzwqplM7kN6dPCEPEz3b+r+7EqZuu/zqZbuVyQe7
         YaFcOVy+NzxA7lI8ton6PLBhJjx8w4M8GsA1vMDRo7t1gc88WLC4PO03hjws8qY8
         NSr9vPv8nLv3yNA82x8tPLNgbLsvjw49G8RGPLwvuzzSLqU81OMJvPN2iLs5xbI8
         sEe6PNVGkDxV4KQ86QvPvA5ZqjpIJ648oJWGPKP6YbqElck8BSOJPAkwszyi2w49
         k3ylO+ItiLwO5PQ76e44PEXp3bojeQI93GuwO2Rg+7vPrR87PKaPPL9wqDz0+yg8
         TW8KPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgH05nu/Z0I7xnL188u1crPO/8kjxEXgO9
         dy/ZPD30STvXX2y8ZVyvPMCJtrv5zwE9TRVwPPGGVLzeWoa85scBvKsuZDyxblg9
         +mkEvPLwfrwFxD+8nD4pOkpG/LsODa+7k6odPLgGt7nb+r+7EqZuu/zqZbuVyQe7
         7T/Nu8l9sDw2Dr88EXWQPLBhJjwWYsw8EA22OkZXRrwrrpk8AUuRPLz9tjwG6648
         7xe8vJLOi7syvBw9g+JLPLNgbLsss7s8BwSnPJI4mDwUKJI8X/oQvB3XGbpS68I8
         VC3HPOrHnjwnya48d9DbvNvkGzu4g3I84YiMPPu5ObtYDdA8+UN4PJJevjzWtBY9
         EenrO3NGj7xGueq6LBzXO4qgsbogHfc89d5SPPlL2Dm0Jqs6ensyPF93fzyJoHM8
         Ae6kOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgOeMcPCD1CbwaSDk65OdlPNro9zyXqum8
         MAWzutHT7TsK1BU784jePCCkHzx3O5A7tcvSPL1odT01CUe8vG5nvH+sebxlLnK8
         41IgvGg+rbxaMTa8saHcvD7hoDwUKPs8ao/SPCIgwzzaX405d8LGPPzqZbuVyQe7
         YaFcOXtr5zwX2a48rbbVPLeYaDwd8gw717oRO0sxozoncdA8KGi7PAmqWzxuzs48
         ISL6vNVUAz0MEKo8fmymu7NgbLv1KBI9mD6jPGMBwjxFDl25jjPWu7+kujuEjOs8
         4ILLPAu9jTzKUfY8McfsvNIJ5TwaXjw8GHqqu6d6nbub1yU9cIeAPK4q4jynzka8
         fNufvNc+LDxQpkA8Iq+RPM3Oc7vYA8+7t6+iO7H0FjyKG3K7ESUOPbxv4DyQtt65
         GVOhPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgIZ+nO++6ELskhga7uMNQPeVyxTzOEGY5
         kiIZPEEjF7ztXkU8KoaUPL0GRDydPZo8iR7bPNfGB7ypaUC7UtLxu1owTbuTiK67
         IzdEPGgZZzzmHew7x/cLvT0/MzxDuy49xgqrPBOhkTxjtxc9EqZuu69v5jyVyQe7
         2lNDPWJbLztKqAW8TKm9PLeYaDxMCek7tQ+JvKwBMDwDeMo8N333PJVFHD2NvOI8
         xnZWvN7tTbzVFlq57I8HPXOjcT3wllQ8YPRfO5191jxSiy88fKzXvPPYkjwhLcw8
         XUz3PMyLSD0GNgk9n7uvvE1BQ7y2YpA7fgL4PFQslT3hDos89VdWPGV11TzYJw48
         icPkvG8SATzT58g86R4EPQwbsTxwa488sEy5O7vzZLyVqFw8v8ujPC3SBD1uiiM9
         k/d4Og==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgbzPwujkKUjnDlLI6gWJSPN+t3jxUGv+8
         tGVWO7mea7xnb947GXsBPWccnTx3MYw7N/e7PEefP7yRJpu82oxIvMraGbyPwig9
         2TFAPUVgbbyZMVK8aUlovEuzljwGcF08yENMOknPCj3b+r+7EqZuu/zqZbuVyQe7
         BlOUO5KA3zxFOZs8S4/BPB7ahDzcapQ7tgaAvA+2CTxWo6g8mGXIPBmCmDyU1cY8
         lQ7fvD16kjzv0Sm7K6VqPLNgbLuCsMk8L2dpPJCewDyfuso7PNmMvC5hUDwLcME8
         /9izPHS/nzxqbNY8uBjkvNC++zv6kKU8fkwmO/u5ObuHYwk9FxqvPOU9uTxe7Bo7
         d1duvWfrBT0hgG88VHcAPfR16Dx4C068HRX8O13Jr7tqjuk7LEpPPAOaZjwzo7e6
         IlyjPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgia+pO1IdTLvMFpa6wmdfPWgvFT3ur7U7
         VSdlO22BoruJhQI8WNTnPPq1kTw2J4k8z60OPWfQRrx24gU7eeREPA3XIDtsRq45
         s28lO/mJ0LlWcB07ixcyvepScDyptSc9GM2+POANVT1ZBss82KxVPTGcST2VyQe7
         edhdPfRwyTsxJ6O8n03rPB7ahDy39+Q5b0Dnu/bkPjz/Jsk8o1ERPfGdUT0A0so8
         0cDju1vQhbxd+IY7Sy79PBuVrzw9+iE75q47u5nA+jx4bcw7LH/9vDrlwzyix4A8
         LL3HPDmdID143sc8nqRNvOOIZ7xINnM8Tj/FPCUIVDzbakw8xVbdO4b1nTy3VpC7
         HIU6vdgu0TxOi3o8JaToPALlYjwJ2wu8fHnFO2vzfrzBeaw8x2k0PPWdljy99mg8
         KsbMOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgzgKkOw/ZD7ziYaQ7df4MvMArILyiwBk8
         Q52HvJ8i3jvxa7K7dz1AvDamUryvfEi8c8q7vIiTDTgGUPw8Vc11u/z+17uneMy7
         Q/YtvOHaJDzxLcm7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryhABm8EJqgvDZ9Rzx+TB68t9O+OwVnUbu6mvg75MGXu+dzKzvmljs7
         cyIuvOWwID3ROV686tF6u7NgbLtTR7U7bnALO7yBjbvX6Yq7nQXbul47SDsMT+U8
         pH+FPBLvqDzQAsY8pg7fvLw0Qz051Ey8OG4FPKd6nbv08M08tQk3POiSiTwcomG8
         RTq+O551MLqK3Bk8RoMbvISpK7yA8pm5THLWu/4dsDuj3YW7LiSSPNAEAjzyxQ47
         s4X2Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg8IsMPNI7ELzOJAE7BjyQPNro9zyaF3i8
         MaOkutw//jvRsHQ6aqPkPOurgzwC46g7u3bbPKkSWbx1J528FdFhvKE0i7qnpm+8
         6O5CvGcEZbzcnXg9XpPtvCGbRzwUKPs8t9knPQdEQDzZO008EqZuu/zqZbuVyQe7
         8IiGu/9PvTy1Ow08qbHXPLeYaDweixM7QI3mOh1gfTo/KaI8N0ixPNtfSTxBrvI8
         8OUevfbeirwtD/w7fmymu7NgbLtyezs9y6bEPBqjvTyd2+S4TMwyvPjRDjxey7Y8
         Sby9PMgxzTxxLfg8NXTnvFe/ibzO40k8ORGdOuaRIzy9Mv08K3RhPKnSyDxEhlm8
         1Cx5vIOQAzy31QQ8brNWPFo9G7sSzdi7d9e5OzwH/Tun+EW762qMPOPNoTzLeAa7
         pxaTPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgKXFNO0ERwbtpQGk7u1crPGgvFT1OBQm9
         wN86PPlrUrtKBHg7sABhPM7X7DpoiyQ8yc5UPBiYabyBmo+8lahAvNY2uTzf22s9
         rNNSvPdMn7wHmVK8N4+NvPAegrsGcF08xSQrPbS1Cbzb+r+7EqZuu/zqZbuVyQe7
         ykf/uoHdLD2xy8w8KkFePKH1pTxZdyI8Vps3vKGGiTx+J847RRigO7g5XDskOm48
         cQ9NvACuLzu3wNY8L4E8PLNgbLu59YM8W/SmPKohzztvsaI7/b14vJMTlTxPFIk8
         ziFyPByXczzd4Jo85SiwvB7U2DyLxyE8dxomPKd6nbt1mJI8x2rZPE/Sdjx1OQY8
         Kkxduz+46jupYWY8Il6EPPR16DzmgbY7Lm2AOw0r7bwVFRY9jpJcvARoTryFPxS8
         5xeIPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgsyOXOi0Vdru9OkQ7NlIRPeXMIT2bcEG8
         gQWiO9xVv7uGYWY7B0wRPOEpkDysu+A8vxKIPJPGDDxEKGq8KOQZvI526jwrXUQ8
         Fe4tvHe1prwKyRW82LFRvLjWqruYzfq61+fsPCUacTvaX405EqZuu/zqZbuVyQe7
         /zs0PCeVazyvFV28YXRmPKH1pTzgAOk7q7ZRvCtxezzwV447GSCKOzvkKjxYEoM8
         v9lxvIbEfjxkD0s82pvsOrNgbLtSVFE8PO+fPDirtTudGqg7NudsvBjdkzymJz08
         7c9HPBqlUjzd4Jo8lcy3vPJ94jwb5Qg8jc0WPM7QijkeJJ88QefkPC4TUTxnt9M7
         53YUu8nRNDvRuCs85b8PPFubBDuWANc8FJSJO34Z5bx16RY9XgxTvC+cHLxChOi7
         3EG7PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg3r0wPMuUj7uTa5e7df4MvMArILyiwBk8
         CmCxOrPGiDp5NRg8dh5+u8IWGT2YVNA8gU6BOnle87ueXTi8v08QvPVDHzx+aQg9
         8Xqfu+irPbyxw667bwQhu3i9wrrILAk8c/PRO7S1CbzaX405EqZuu/zqZbuVyQe7
         YaFcORS8GrydHBI5Y7GrOqH1pTybley6WXgoPAv6STcn+K076MXWO0jMqjzFDoc8
         4taVuw6EiDuvahI8dCJjOrNgbLtEvH87q0QCvAiqmDug50i7j35MPL8yvjqAbco7
         f0WJOtgM7DuS4sM7A8F9u7dYXbteuQQ8UtiTu6d6nbsMZbY7qugBvODgdDr98Zu7
         bEQpPPLEgDoTODA8HQA/PM9XhbplUye7WzpFO0v0cjz+GK+76dY0O2jqf7rTQAS8
         2OHtuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgUH9JPNsc9btybSy7df4MvMArILyiwBk8
         wgvuuuJAzDtv6rA7ponju+cv8zw8iVk8iL+suzZzDLx0v0C8I0IkvHibB7xHhKg7
         kxSEPV2otLm6pSu8scfrO/jvEjtL0lC5vqYrvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grxrlmg8ouCLugU5xrzwxKi7WaKeO2UCkjuC38O7dIl1u88IDLyJZxi8
         DAXtO0j4N7zeVRS7/tsVvLNgbLtziRu87jOOO1fInbq23Rq8cbUmO/NmODvIw8q7
         p51Ru5AvJLwOBSi8TjcXPGH0EbwYipa7DvMKvKd6nbtpURW8EOKhO2AbWzriWZG7
         60+hPN9tArkcEiC89XszvD4OG7wt+9m7yxQKvDvnibyTQEA8PDUGvCdWx7v46Ra8
         Lxtpuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgmCF8O+CtI7xkF+87Ht0+PNro9zwKZga9
         kZShPCrQ6TvpvEO76uqTOgvLE7xzuRG8bxESPDeBOLxB+2m8IT4EOr4YgT1NtZa7
         SmwRvHL9c7x2oQK8Y1vju1afwzvILAk8mUKdO6hEHzzb+r+7EqZuu/zqZbuVyQe7
         ETgbO7bfBT1jQqM8WrHbO6H1pTxwzog8LCviO/nuOru+rDE7dan/OyFHQzws8qY8
         L9C5vPXdhTq9MB68xZSaOrNgbLuG8as8M/KcPE08yDvOMes7Xz3fO80GE7qZ3RA8
         TAl7PMQClzwkXIk8NtiAvKcmRzxZhnK8DH/XPDl+KjzgOos8Hrg2PD4WPzxR/Ww8
         ih7OOx8w9zqxyh48U5zNO8ssXTu1c6k8+Y2cOzpCsDu0Q/i7dacEOjLhfjqFPxS8
         uhRfPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqP0POwUQGLzQcwI8df4MvMArILyiwBk8
         yWMqPI/IlDtAVou7em63O0R1Q7yhtBG8sFTRO6zQcrxVz1W83mfYu0fMxj1yLGm8
         kyxXvLErl7zLw1e89PL5u0pG/LsGmcY61+fsPKhs0bvb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Gry6zMk89fsZPCURxzypG0U8Gd20OyZkaLv9t7u6yit9OrwWm7uhgw66
         xhLWuwvekbzixRu8y/Hju7NgbLsDM8M7J9LaPBCKfDsickU8PeoZPLURXrtSJlE8
         5F2CPGKNejz3zJE8z1SUvDapjjwKBpK8ISvNPKfgGTydjLU8AuWVPCW0ZzxZb188
         sogUPOFUsLpssLM7jRtlPK9ouTydqCA8soYaPFMZsjsDjL+7vo+zOybovjvePhy8
         NXz6PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgydljuxi4KTuPNns5NlIRPeqRCD1mhfY7
         L961OxdvpbxSwCs8GezvPOcvVT3Np/A8wfzuPJu6PrzETx09biLQOQIjOLwP8C27
         luLcPC+iOrwrue+7PWTAvIpfZDsL8LQ8EOB5PIAOND3b+r+7EqZuu/zqZbuVyQe7
         +ovnPP/KOjyA/4y8bRbOPB7ahDwJQ3g7ueXPvPSBWTz/E6w8H7H9PH6CGz0xTgM9
         YthZvH83izs6X+O7P3oiPbNgbLuctII8LA/tu3dAzzzhHxM86dKwvJZ7kDwS8iE8
         s1yGPC7WlTxFabw86/ymvCaxe7sf22A8ZuxQPKP6YbqWoeA8TGSrPPL8ijxYxWs7
         8frTvDA8aTx/Lk88Qg2zPFLShDyGluc755XcO/Fdnbw+YrM84emvOl3rFjyqqQM8
         7kCIOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgfzDOOtgT87vAr9U7SYuKPdro9zxF8vO7
         6TpOPF6cd7jlK8G5mky2PELxAj39oaY8SMMSPf883Txbtwu80WuKu7RaO7zhtDm8
         0TVyu1GLdbvM/4G6QGENvT0/MzwGmcY6DRT6PNGOIz3aX405CCLdPQRqHj2VyQe7
         edhdPZzc5DpT1dI7BiriPN9nlTyWnh88uKYwvPtRgjygR2I8mLO3PCB2GD1BrvI8
         PoSLvP+Ctzvn7fk6bsnEPLNgbLsytK08eHUsuWWdvDxvSQQ8YIDNvOksxzwRDAI8
         MoiDPMsxrTwivI48+cE6vNJCZzpQjdQ70IZTPJCSKbveMYY8XyZ9PGZCgzx1uCM8
         Y+lIuxDzATxXvao8OGnXPGk/xzx/1l48ZvxlOwra+rxLsRA93c9CvBESBLzzgvi7
         TX7wOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgjfeBvGQ4WbwO+uI8df4MvMArILyiwBk8
         pvf8PPs9Uzw78U69q/M0vNynS7x4zCe8xk+IvK5pILslD3I74MMfO8rY97q48oK6
         q+DFu51PwjoicXY7yDNhPNI2O7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryWEo68JjzDvNn0xLvHL9g81YUAPPmNGb2gby07uaaku+hd8rpOels7
         qRTxux/lMbzfwmU8xZSaOrNgbLscV5s7kmbMuxFyJLzJZ588BznJOyJGA71tFu66
         xNSNu7srkrs8IkW7D5eHuUdmObwFrHy7PBK9u6d6nbuC5yC7REiRvDoxFbyaNMc8
         +6eEPESbR70wK4e8I66ovISpK7w8r+G8w3rAOznVfrwlqo48xqWqPAEYrjzBXYc7
         Q9owPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgxuM7O5rgA7xOMcc76BQbPe/8kjw11ZQ6
         B5WNPHNsrzvyvIY6i98vPWgAGj3DBoc9qzsTPfwAbzy3vf66J0qgOzNpirtUmeu7
         tXm7u4C1OrxUOjo6b703vepScDxI11E9ao/SPJCNZT1+0TA9uklEPlULkDx212g9
         O97VPBM9VjuwPVc7G48FPStGBTz/ZN47V+0gPNK4Cjxky/Y839/lPBYa/Twm2cI8
         8X1AvKEk2ztOlFe8SGRgPCVbPj03iIw85WfbOimY1DybCKM7qmOCu/V+jTvjn8w8
         iq29PEcNyjw3VG88nUydu056PrvXvy68AZyDPFw9Nj2yDek7/BEEvMMvtDyL5y08
         TCuuOpN3a7xwa+g8QU6GPH8Zs7manHs8BlNVuhQ2sLuMzqc8PXOuPPu8Bj0JHO88
         s5AyvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgK6GDO5Evqbuj3QQ7mdckPd+t3jyeIE28
         +kZ3PG6+RrvD5P07RbdOPT7L5TwblAQ9BV8bPXK7bzxCTx28XmPhu7xHLbp6umy8
         j0wovCkGRbzNWZI8SWIlvQX3WzyptSc98n3zPNKf0zyY60k9CCLdPVULkDx212g9
         XPgfPQ/j2jsliMA7TtMIPbBhJjyZZUE8Z1ZvujTKMzwc10s9XuYsPcnQiD36TwE9
         jq3Au4fLVjvVVlq8zOIoPU9VCT4dzbA78DF5vLpEHT2adYg8UdJSOWAHcrtbfCA9
         pqUIPXZ/aT3sOhI9eFJVvLTsCjxmOHC8JE8iPTHGnz36YE08+XDZuyyh7TzbjKc8
         GyzjOob2NLznWQw9TgPSPPR16DyVObq8vSyAOzHSqLyyvis8fY06Pcf5Lz3yMUo9
         cDCuuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg0TITO85vxLs1O5E7uP6ZPNro9zx4vxe8
         Ej3kO7nXFbsKPM46rrQJPfSQUDr/V0M7ol7MPC4LhjvLUl68iB8lu1u7gj1X3ka8
         7rVOvAhFpbxYNle8mygqvPjvEjsqplM7Bpu3OzGf9Dzb+r+7EqZuu/zqZbuVyQe7
         fZdXPLy3sTxxvNU6oUrNPB7ahDyKHzG7n4IpO8b3aTqEcdo8R2bTPBpGqTzFDoc8
         b8tQvMD7sjzTiVW7iL4dPLNgbLuX8Cc8VW+iOzbqxTwxjoS7xMZSvKrCnDwn06E8
         7aaZPBR0LjxrHDU8nQnxuyR1ATzh7Ls7VqrIO/u5ObsChAc8i9qtO8wkozxUjDS8
         yJstvMuoSTxA2RC7AsMRPPMdm7s2tto7vU00OsHgirdISAI8YvmhPOqZmzxVAtI7
         2Ee/Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgCv81uxYukztg/xu7rh9CPeVyxTzN7im8
         pLCaO0eCuryZ3FQ80swpPfLtwTxUUYQ8f/0aPdEdKzzZnH463w/au5VtOLziZTi8
         7gsuvJVPqzt6zD08apFSvSIOLD3ZpBI9dUiXPGNmhz1ZBss82KxVPeub5jvEFe09
         bAWFPYQOYjv2BzE816UBPR7ahDwC3Yk7NuOYvJJOBTyYKEU9b/s0PVOUkT3USAk9
         nNgSvPdzNTwO1NW7Avw2PdkSCz39i5I7Tddhu5ihGT3mPuE7uM1tvHbhuDyxPwg9
         FdMDPd0UXD3hzRc9/4R5vJPvBDukvIo77BMgPTCMVj26gIw86XR9O7bw5TyTaqI7
         RRwwvJXHbjy/TlA9Ox40PUCBMj3UjQu8ZhvDO8gDjLy1OZA8Mt21PHAEqjwBzaE8
         b1JhuQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgzIJMu6Mwn7vRawA85OdlPGgvFT1lJwi9
         YezuuyafHzvHfZe7Zzh2PSAu0zxtLkM8TpcFPc7WgbyjDKu8NxptvMaodrw77W28
         rDYfPt+lg7yODVi8LKfuuwX3WzzhOee7vqYrvIAOND3b+r+7EqZuu/zqZbuVyQe7
         /PJ6PHl2Cz1Ros486WAIPUSrtbwGRQE8StoEO4wbxLsC6gc9pkJoPP8QEzsJZT48
         Uei1vGagirw3HoK7ueqRu7NgbLtUfo48uziqPB/MjDzDbXc8Uq5Eu5KnA7wiuyo7
         dlPOu4IfEby7Y+O7P+sQOw2ZTrywIWc7zck3vKd6nbuCp5+7XUwAvBeqV7uush89
         pBnBOz8dqbvAUKw7+muhu2av87u8zh+86eKUvKUlmLvk5Ru7UE4PvL3Jxbuq6Ca8
         fFNaug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAggL8fOxo25bujn647XYS6O+/8kjw8Vwe9
         u5WCPGpNF7sF/vs61K6dO26QFDxJHPW6bAhePAR8Z7w0+nm8T7pCvNk23bs9CJw7
         d8N8PaV/ljw5/ze8b2mRO7jWqruYzfq6T2NUu0452jrb+r+7EqZuu/zqZbuVyQe7
         7T/NuzOOAj0gHm48Tl1+PB7ahDwOcgo8YwwYvO2NlzsIho48phWcPEaQuzzg47Y8
         7GKXvMqoYLzMTWA7y6+hOwQJEjznkXo8F08XPGp6mzyi7f07s8KFvBb0Mzz0wcU8
         Mc2kPNVGkDwR77k8/nORvOZCkLwoY6c8BGXtOlN5kTpPYbc82EGKPO3HojyF7hE8
         BegkvYCxrzyRAcA84uQAPd16xDydD1i79jzmOwVvwbs7uQ08hX07PJBDIDxglgG8
         uLYxPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqKUjO3Y6DbzQdeU7LK4CPd+t3jz0ZYS8
         NujcO/qoiztglGW7acLyPOQNxzvsQDw8iOj/PMgHRj1MV4S8ADIGvL2Y3rvGthG8
         E80SvLRLrLyGAC+8dxUCvXi9wrq9LNo7WMwQPRPmlz2Y60k9d8LGPPzqZbuVyQe7
         YaFcOUfVIzyCxfU7TO3vPN9nlTw26q07FMzNOPA3WTu6Duw8OmmyPKTYrTwaPhU9
         KooTve3DgD0GdAi8dCJjOrNgbLulQxk9DPHKPHSQyTy3tmK7m74pu/Po1DsDUFc8
         vNALPBqRaTyXouQ8IBMVvXSphT1NlUG8R8JDu6d6nbu/OBU9RgUVPWrjSDz+sLI7
         nNg7Ohw9rjsmftU8PTWcPOtbXTzyZNQ8UWbVum6Y47vkpEk8yVOdO/L4kjuQtt65
         kKyyPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgnFAnPMb3A7zbTW+5u1crPO/8kjzQSAe9
         xPGzu/ib4zscjYo6SYnmPBhRJjpP7GK5DeuWPK2Bgz3XjXa8hiVjvM3CerxamYu8
         2oxxvFnaqrypTSO8eXu6ugl/Erx0wG27JlIDPGdDYTzb+r+7EqZuu/zqZbuVyQe7
         8IiGu8l9sDyzasw8tdWxPN9nlTztb5+7i+aYOy69nbjF54w83/oVPJfwLTyfB488
         du6bvOfXTT3OLiK8nUw9u7NgbLusl5M8tfynPBFSUjwzLRG70BMpuzjm1zvEjG48
         dJ4dPINJbjxEY+E8iRoJvcbGdD2IpuK7lO93u6d6nbvjbg49qLILPQe9VzzIRbG6
         zyx/O2PupztSgXo84fkYPNTSVzygl648gF0gvCVG0DrgBlE7hQLGuvxAl7v64I27
         8Y9IPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6XPqOtI6vrsPhpc7L8zKPOXMIT1KqDu8
         6c8ZPHA1Y7uMYwo7HctqPICh4juC6Kg8FkaaPGFBLjuGIYi8s60lvFew2zxWuvM8
         oNhlvCCOo7wTsUu8yCakvM4AgzoGmcY6CZw7PSUacTvXptE7EqZuu/zqZbuVyQe7
         7T/Nu1iFtDzocQu6A0WVPKH1pTwnifY6S1/Bu/t4Gzx1UpU8mXKAPOq/pzzTse48
         X5CkvBD/Bj2xcWI8B3DPu7NgbLuI8rE8OzKKPGh0ijyCyjK6xOeUuojg6ztFkpw8
         IWtZPLDjijyKeMc88pGwvCylPz3Wank7rjxEu87QijnUEbk8cnjaPMqihDwoF2y6
         v3aHOwZ9Bbsb4MI8eDWePOLpBLxeRus8W4+LOhkGlrwi68A8Sfu2Oe/9sLrzgvi7
         OpTlPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgWs8AvdPVZ7w+OSw9df4MvMArILyiwBk8
         E6OBvGKCxzs21l28KltEvKDoWLzQ30S8CMzSvL4JLjso4ME8I1GVuy6YmLs1Ci26
         Y/nFu/b6hrryItW7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grzup3686yXZvDZ9Rzy0Aoq8qP6GO2ORX7zLe0q8DASxvPzaP7wxJ2C8
         7mVqPDvx5zxpDs67NH4vvLNgbLtlimy8HyHbu+oX2ryECna8ic03PIPNBbzQTIa8
         CdS2vFJ0fLx8gpS8WHGkPBhNojwEl0M8yJZPvKd6nbtqs6W8fpaku+/bvry930u8
         NKeAO5aezLstufe7Dv8gvFWXILxYmJA8mU+VvIYFyjsNIV68f5iEvEHM7LyQPSy8
         k6eSvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgoVj8upJZ5TqmR1S5u1crPN+t3jzWLum8
         PLGEOeWcabxK7vI7rBj5PHxBhTx5+Vk7lDy1PLh2LzzsN4K8HKkrvL5iX7xX1na8
         jK0JvM6GpzvGIt08+uB+vHSHCjycWUE8c/PRO0nPCj3aX4052KxVPfzqZbuVyQe7
         /zs0PDOOAj3uQZg82dq+PLeYaDyVKtE7MJNaO/8hITvhqaU8Ve+VPEjMqjzZytI8
         /IkHvYOttLuB1p+8iL4dPLNgbLtTnAA9Jo6UPGndnDymtJI5L8PmO3cFrjs+42c8
         TRkOPGl4aDz+dmA8UdhuvBqYL7yIMIq7v3IUO6d6nbsxRj48/dCAug7DFTzwjWQ7
         l1BDO8izkTszogU9lrjqPI83Rzyf/Xk8Mcu2O7+A6DsNyfM5exRrPIONSTx0Uw48
         Q7FfOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqvhhukMcebwRRIo8R215PN+t3jxtHQi9
         sKE5OxunpTwcYIC8Obu6PDx3cDtnaEc9Uf+UPG6WXrwTDPC7AWYGPn1bcrxSGoq8
         RXBevEMej7zAWUi8it43uM4Agzp0wG27NgPWuhOhkTzb+r+7EqZuu/zqZbuVyQe7
         dfsJvFBqwTwmSsw8cAu4PEri97yvXQg8aeWZPHHS0LwI5Dc8FZIHPKCcdDtVcy48
         eEKZvAeEWbwtDpi8myucu7NgbLvonnY8k5J/PMKSLzwZNTO7IC8+PD2qVLw6PIM6
         1k80OuF0CbyFX927pOiCOyPQm7vE/K+7gx/7u5rNFLsxzH27C1KoPPrilDteL4w8
         g7+9PPQOW73Q1mS6HO9gu1YlArzSlU88+gYbvFWTwTs/mlq6ph0WuySq4jqQtt65
         mQWMOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgyvztOnsgGTzZFjy8pqN7uwyeDLryCQm9
         UuAwvBreF7z7i707LHIPO29M0DtrcGk69ZowPNdafLwFiai87UxcvDn5bLy5wIg3
         E6T9PYY2NLybQFG8tMCdOY7nmjvILAk8GiIEvNKLujvb+r+7EqZuu/zqZbuVyQe7
         ykf/ujOOAj3LGc48SWx0PIlU57wvCE+74tEeOo1j1rv2ELM8Dt9KPHZCHzsVlwY8
         gMaZvLV5orzqvrS7nUw9uwQJEjzDaGY8wzrNPBJhhjx4rEu75RuDOxTEKLwYQfg6
         sdgUOrVbBryGp9a7YvSIO5tpjbwK++U7S8H/uzlmF7tjBJe7aa+PPDe6rTs7xKg8
         i9NkPLycH706q5k8kRwuPLhhMbthntc8DDyGvF26OLvOtQE6dn0LvEziHLzePhy8
         Wys+PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2rPyvMGzYrx2cyQ9df4MvMArILyiwBk8
         GbKEvNZXsjt1UjW82BZEvHuUOry9nVa83jTNvNFaVrozwAo87nE5vMCq4bvAmPI7
         nP6Tu4ODUjyvhnS7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrywUJS8iOvzvKH1pTwKQWi8f/68O8LZHbxP3pa7l3Luu/zaP7wxJ2C8
         7mVqPDQvXj2jKGS84RwgvLNgbLtlimy8QDSKPO4W5rtvISu8JNmbPJRHm7thGzW8
         I5RmvFJ0fLx8gpS8WHGkPIEqHT1hUaO8iBtJvKd6nbtqs6W8anpFu9jDTby2F3G8
         xm6bO0vg6Lu5jjG7uOuouz4OG7zk5gE9w0VsvGDJ2zswLSS88UGsuyhX0rssQAy8
         o51SPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg2QqDO6y2JLx1Au07ot1YO/+XDjyVKN+8
         VWHbPA33+juHzSO7sbfcuwuD7LvqTAS8USpUN110gTuUCRK8B3UwvJwdW7weWja8
         3MfCu7VwcD0PM5y7+hIjPEpG/LvEySu8Kv9FvOltj7vb+r+7EqZuu+ub5juVyQe7
         ETgbO1BqwTxpRoE8ULELu8fG1rw+6Ks8v/vWOzM4CLvWg5I7JQNwPALlsDzTse48
         UrMQvY+V9zzPULu8fQZ6PIjLLz7KJsc8nTfXPC2qMjwo6yc8O8Nmu4PZjTt+bM07
         se9OPATIBT2vtt88PF8MvfXCvTz28bG8ly+2PFKeHD771aY8pP/XPJ2fIzyt6nY8
         wDIFPHV6obrN9nO6wYBHPBhuaDx+pvg86aoPPOX/rbzxnUk8CWsGPNqOMzyz5PI6
         A04jPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgeteUO06RNrwkzgE8mdckPe/8kjx/Fui8
         qXyhPOGmRjyiRau7q6maPO+EzDuFPw48ZJvxPNmUjTxi40W8//A5vHOnb7zLjoy8
         /mtKvMCkkTzb53k8IQrGvPAegrsqplM7ytYqPNGOIz0j0pg87CMLPl7OdD3EFe09
         uipMPYWYLTstDpM8kWfOPAU5xrw987M8JsU+PO1tp7vGhZs8LzLZPPF3OD0xTgM9
         ChM+vbM3xzyUttC8wqF5PXX5Ij4Wxpo8LREKPfEOqjx16Ko8UTpXPMErXry48YI8
         2CO7PBWEGD1xz+I8KnUpvXfSsTz3twe9I49WPc7AKj6CnaE88YQKPU5fiDwTt3w8
         rHxEPNbyY7s8/Qk9xY0YPVnClD2XkQ49hinCPEOpSzz65GW6ZgqLPP096Tz7wIU9
         +OrsPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg9jiOO5mWLbwaPfY7uMNQPd+t3jyVNfO8
         YeqmPF5xJTzUkIG7sDVIPK+FIztaShU8CAzOPAaS9zy6aJS8mpxdvMybe7yOgYi8
         93ZWvL3NmbtsjJs8rMypvLjWqruYzfq6PhyKPHKgsjzaX405EqZuu1ULkDzpNG8+
         GF14Pc6QdztHhLI8ED+iPESrtbypZbo8f0c8POtZd7u9z2k8HSLLPAmzFz36TwE9
         HUM8vbRW4jy7+cy8GfFxPWInFj45a7Q82aIEPVAwmjySxp48SuE3PC6rJbwWm5I8
         0VLKPMZZHT10Mu88OTAxvawmnDwRLgm9hoNUPXeUGD4ng6E8m/8RPdX9njxOEIE8
         us4/PLfzQLvVJfM8AocPPUE5jz0Gsww9APbOPNJfTjxbE1Y7o79/PBiQ9TyNFY89
         wGLmPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQlfNu2jwIrzOloI8QxToPNro9zxNi467
         O+XqPMKQSDr3tp+8/kRUPW/2vzzVUgY9pCobPSikI7x2RqW8BYVzPYLLGDxunTm8
         1xFEvAw5j7z7jgw8eu3nvM9Q8jzW5KY8k6odPGfNbT3b+r+7EqZuu/zqZbuVyQe7
         /PJ6PFXHXzxa+NC7ytoQPUkehjvLJPI7kuUhOyTGTrx8CwY9IGbFPF9pkjzZytI8
         EYidvGhVV7zKmxu8T5jDOrNgbLvYZe48HxfNO21z2Dxz51s6IIcbPL4mRbxmU4Y7
         trhbO268SjtDtg48VcBsvCGcMbx3y268DI++u6d6nbvWH5A84o1punEIkDtAF5s8
         K6FbPJPN57xsMJ08rUuZO5TB/ruTdnu6641MvJLaHLwQkJk7ovuiO0zdijzXjxA6
         QjnGOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgWSY4vCuBxTw4fIK8u1crPGgvFT0/UAO9
         IPbSuqEZGL2x1rg8GJIouarc4Drt+m88/wBpPEr/e7yT2pa8XtE8vFT/AT3ZtTk9
         ip2Eu2avlLyPAVm8sizcOtI2O7zhOee7Ny9FPFXeGrvb+r+7EqZuu/zqZbuVyQe7
         dfsJvIHdLD3Q/Mc8tXmHPMfG1rzvf/A7aLvdvEtNkjxKjdq7f0h9O2X7pDvVBZE8
         Z7yTvAT4jbx+usk80c21u0z/Vz2vP5k8xlNRPI3k3Tukgaw6gOahvK1CLTzKnw68
         RjWvu5af3juaMys8xzt3vFxahLxLapA7snK7uoH3yD2Yfhs8Q6rTOwAcfLv7j6Y8
         MgsMPF3NbTrqTGe7GchzPGgGuDwZ92I8Louyu5QXKr1Jn7Q8rrNOvBb/kryQPSy8
         4jppvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgIho9vBHcGbt0Wks8u1crPOVyxTyTwwW9
         HdcnvKySpzn6fPi7Jo9zO7yJObvbM5Y7XpoUOzZcIj3pDuW7E4JjvJKLeLx4FYO8
         tU9ivKhyW7ybnOI7tMCdOYGO07sODa+7c/PROyUacTvb+r+7EqZuu/zqZbuVyQe7
         ykf/uofn6DyD+r88dAXkO3OxJLzHYkC8+jb1OhyNELw2lrK7oHshu9qSPzdaZ807
         chtvvGoH7TyhhbK8a/8nPLNgbLvzRyA82m21PKKueLowDV68JX8Dukzw67tSZAe8
         3Wm6u0gNVbveYuW52n3wu4j1nzyuJ7O8EoTaO6d6nbsElK87k3SXPDMdhruo9T28
         eH3CO2lzCrwp7qI6iWE1PAypkjwP6wg9VB0zvJeE1LkmjOu7z/N/uxwfpbt0Uw48
         7i1tPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgsN6qupqlR7uUqY47QxToPN+t3jzajrq8
         5GpUPF+oXLwFgL474Ou2PGBYQD0vReY88h7FPBDKM7wadI28WSAovNctIrym/ka8
         pOnrPC87Dz3IfR88rMypvPjvEjsL8LQ8Bpu3O1hOPD1jtxc9d8LGPPzqZbuVyQe7
         /dSgPIipQjwubm48r0W8PLBhJjwyXoc8UBg8vJNCurqb2H48ghiLPCS/ITxS+Z48
         CeSdvBpPULuvy0g8L4E8PLNgbLt+E848uXOLPGBEjTzs+6g8COG6u2uJHrz0nEE8
         DOOXPKRFbjyAlI48OsB3vKY02LvnJYU89nVMPKd6nbvtPYw8cSS0PPbSmTyhNvA8
         3vnsO1Lj17w4TjQ7gFtmO7hhMbudcn88vpEpPKmJSbwjKl47sbwlPESxfjzuVec7
         RbtqPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgRR6burNtobuEqcw7o3szPdro9zzSPSG6
         8C/dO62Y1btoKGs6gbjgPNnj/DwQ6W08sOj9PLropjsfI1e852AnvHabCLwWGdU7
         hv39POHEn7sANa+7NAz2vAX3WzzW5KY8M2PFPIAOND3XptE7EqZuu/zqZbuVyQe7
         O97VPOzj3zuXFye8XCHgPN9nlTw4or47zYvXvM4IqTwgMHg8LHu3PApRDz1y57I8
         XfsnOYsQWrv2sO87qFnHPAQJEjx/2hs8DCKEu5rPtTzoKaY7vr2uvDBlnDxzMxg8
         EZJ7PDdgjTwKPXk8NvgyvAfbz7mJ0Em3QmJZPJCSKbvDYE88KUGcPF94gDyBvbQ6
         QDIHvc4hjzySoMs8S4TyPMVj3Ty20pc75NIkO9E1v7zTLNk8zvcxvC9SE7wSlRG8
         cBFJPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgglIPvHyeB7yGj4U8u1crPGgvFT0I0QO9
         0empO20NiLnP+0i8t911PRmk+Dt9/kM9gxPVPEMG7DzS/m+8FjdavP29erzLEom8
         pNNfvC4Pkryj+9Y8VrjLubjWqrsODa+7XX4QPNKLujvb+r+7EqZuu/zqZbuVyQe7
         dfsJvIHdLD0rXMQ86/nePFNVyDuTvEE8o18DOq6wfbwI2MU8eG/dO1HDHbtDkp07
         6EPru9gtOzyWdlC84RwgvLNgbLtnM+Q7l5ciOm866TtG9z08Bn+pup7P97t5kIM8
         Lh5NPBQrKDypvfo724fvu3DoCLxtHje7fPCnO/u5Obtkau87eyGzu/T5LjzfdoQ8
         q3afO7XRubwAXrE8fGQYPKxmx7tWOSQ7dkJ0POUpJ7w7jNK7PHsdPQS20zzpZ3k7
         eus5PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgzOQGvIiXWzx4QOq7u1crPN+t3jzEDwO9
         zVwAu33L17zA/mM8PmVIPNem4DwyT1w8Wse3PL5fmzu1moG8UJk7vNJGRLxi2X28
         SDr0u7keXjxj5eQ8U2M9vQCBRT1N83Q9o4dfPEnPCj3aX405EqZuuzGcST2VyQe7
         2lNDPTOOAj3CcJk8fYCgPDZ9RzzX/YA7OR7JvNRRaTyvlzs85gLYPMPxNj2eSgc9
         bymqvPVa3zsXmWK8/KhwPSVbPj3SHU08snACPLXRtDweThI8dr3xvPtDdDwEWhY9
         qrYgPX5RjD0FzDo9sq+PvEiXEjsBvvC79+dZPacpLj2RPqU8a4j2uxAuCz1JFuk7
         23wOvS1BmTz/aIY8ZPr5PLKgbD2BHXw7gloQPJcPZrzXwBc8+W2BPJaOAz0kwYM9
         /7ZxOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgq0OcO8UpdLsffhe5jzMWPeo3rDwd+Iq7
         8bsXPPulyrsqnhw8PmboPIb/qzy8EP883VXwPCkuS7tcp8c55GkdPEE0drtJ3gy8
         bzP6uvE0JjzBTTk7CoX+vNwi6Dxszoo8AAM4POANVT3XptE7d8LGPK9v5jyVyQe7
         +ovnPH+WpTvdXBK6Hi7ZPLeYaDw1Vpc8cNY9OmEqS7rAGWQ8ivtwPK8VNzzpdio8
         2tFivLDln7tMkje8UNf4O7NgbLvJ45I8X1VvO9KPezxB/448ORt1vOuMLjxo6Vo8
         ZxmgPMR7pzy+B5Q8Xo1zvLzMhrzzP6U76ohVPKfgGTwVDpQ8NturPPXkpTwGIaI8
         mnugO69r2Ltg4j26HaqpO5Xdwbv2T2g85+RtPEgPH7z4SxU8DUgMPFifTDxlSuK6
         iTuDPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgJ/V7O7FN17sceXA7BgFHPdro9zyjLXe8
         a5u0OyKIJTrbiRE77SrxPGaZ3jxyanY8o4UAPW+ntDxzzXm8EHcjvEgQLryALje8
         pomIO7/lG7z+YiQ82yjUvE7OMruh2Zg8ZhcUPROhkTzZO008EqZuu+ub5juVyQe7
         vIKyPJhxszv+ba87Wj3gPB7ahDy59C077Qhbul0/UTsaMwc9yH0OPSA6KT2tqvY8
         mnW/vHJPwjwdMt673vvgPLNgbLu4AoA8jT+SO6Q0Aj2ZkNc7VhuEvE8lqzyBfgg9
         VFwAPWBsTj3n1wU9UthzvF9FRTsL+547XkbnPJDwyjw4cXI8EE/uO+vO3zwBc9+6
         D5uaPKmQ4zwtvJU8OF37PDotvDwo5gu8a0ymOyMLL7wh33E8qQKBPDH0kzydz4E8
         bWZdOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAghdyQvMMwKLxgwtU8L8zKPOXMIT2EMQa9
         U9OTO3tnkDtETcm8/nhxPQsV/jxHfGk9sr0EPaZdgLwCD6q86JJrvM00dbwCLIW8
         KnkRPnRi/rovDla8SBo7vFmFjDwqplM72PPPt4AOND3b+r+7EqZuu/zqZbuVyQe7
         7T/Nu1iFtDxLoco86wYGPfCVA7xvCQM8b4XZO+yN7rxvy7Q8t3RZPKCcdDt9eiY8
         /GS1vOVWlLwirk66OloBvLNgbLuNbHE82j+8PJ+DjDzdRm08M2vhOIzy2bxg5bm6
         Ce59u79+I7zOOgm8PlK+O3MFhLxKX1M8f2YqvKd6nbvvTem7SFAouuG7rjjtxfI8
         KAclPFah+ryNbzi670PmOjed6LtSs5w8bdZvvAeKA7zPKVO7X9A2OBbZ5rrEkyG8
         1re3uw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQiCmOkH/vzupeO+7R215POqDczxDiJK8
         NA1zu0PPbbxM1TY8UmuTPNs8ezyq8Qg7gDyrPNrIRbwdNpI9Vy/+uz8a+7v4bIO8
         iYRCvK4OKbz20uM709wevEuzljwqplM7NgPWujGf9Dzb+r+7EqZuu/zqZbuVyQe7
         YaFcOQ5PTjzP1xw8qLmaPEkehjuV9Qu7G01AvEGlLzwEbCw8nEpfPH3bZzy63L48
         Y6sXvV/VRTxKdKW8xZSaOrNgbLsC6RM9XbrYPBE4cDzPYYm7gTn8u2hAHTwfECe7
         hNL6uQ9tUznH7+86cdkDvN/8jDyOmIW8NwiGu6d6nbsZ+4I75eUwu4WhxzpAKIa7
         EKyZvFL/gDyLM4Q6JSawO1o9G7slB9o7E28gPFJ9lTj5PoI7icKDPOIrnTy99mg8
         O8qhPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgsklIOwo8R7o0ju665OdlPOXMIT04JwW9
         0OaDOxDvELzV/RQ8s6DHN96fgjzrwyI9H+RePCC8gbxRGZm80aA7vOhSLD1nUSw9
         +cU6vJytmrz1Ela8nD4pOoGO07tbsw+8LeqCO+ltj7vb+r+7EqZuu/zqZbuVyQe7
         /PJ6PNdWFz2yY8g8kKzDO6H1pTyc4ok7ycw8vG7dXjxd+dw7ZMwrPFKBEjwyC4s8
         pAF3vAWnnDyHLLs8qvPJubNgbLugMmY8RPjWPCJkMjwCEuo5CWmAukiSvztbXJ08
         pyx0PJLxgDyG+Nw8o98KvQNBTT1gpC48BAkHu6d6nbumaBE9DHP1PCODizw8prs6
         GquUukz12rrQgYQ8SCJPPPhyCrxTO+88GgW8uG72HbzoCyg8fREQvFPHEbwsQAy8
         pmvBPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgnzkAvXxDXbx06ig9df4MvMArILyiwBk8
         ljiFvBL+tTsZiji8Ox1DvDoFObwIw1q88p3GvLl01roSLfs86V48vDg/8bsUK8+5
         kGCyu7XqYDyd1xK8rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grz2Lp68NoYVvaH1pTy1Poy8iPtCO+FoO7zOpDm8ACCivDYmNrsTYG+4
         JMj6uwLN6zwmOha8NH4vvLNgbLvZxfk6cAWzu9JlxrwGDG+8PbdAPGQk57u7GEG8
         qPiSvPzp5LvnQ3W7kfwmObcuGD3zetG7/cFQvKd6nbvn/eq63aAlOynYlLzWfHW8
         M+DiOz9C1ruY5H67XmhPvGwgJrxESs87TmeRvMarUzuDd0O85JcvvFMumbyQPSy8
         DSjuuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgHF/pO2FgKrzDFKE7u1crPO/8kjxvXge9
         k0FtvHOXAjwzQ6G7dmuYuquv6buAJBi8kzOrOxPfaz17AU+8E45ivAPYcbzWun+8
         AzhgvBSDgLwefBW8kf2uOgl/ErzhOee7ytYqPLgGt7nb+r+7EqZuu/zqZbuVyQe7
         dfsJvMl9sDyZl8s8qj2wO1NVyDt9l0e8UAtFPHLWkrvsIwu8zDQfvBYeN7nmljs7
         Qv06u1vRDT1oH5O8/tsVvLNgbLvrmTQ8vcRFPNRNs7s2Oki8z2GIPIyGY7uA1Qi8
         FIzauxMrvroQEFs7Nqw6vHe5ND3Buca8T4z7u6d6nbulgWY8gaIVPCrgirvBBYi8
         tLnTO7YQM7vWeS+8FJs/vD4OG7xXNRU892A7vOE3TTx29sG7+vJcu35DFrwSlRG8
         l8S+Og==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgXn2PO+E+JLxxUeE79dbxPO/8kjxcTAa9
         i9PzPAc6AjyI3ce6/aZVu29ZyLsHCea5F3AsPJ3wCz3RIB687+NjvBIBUbwOcoC8
         8AQvvBwhWrujDag7ekUbOwl/ErzEySu87jq5uyUacTvb+r+7EqZuuzGcST3EFe09
         fZdXPIA/xjsimrY8s819O+d+DL3fnPA8leA0PIh5XjvL8OU7jGqqPFDLFT2eSgc9
         yW1KvfpkKT1rWM+8XDkYPSMAmD6Ncag8GHAKPbPpUzw/WdU8WY5rPI7SjzsO+3o8
         meLmPJwWQD1EoB09Q5p1vfhvHD235SC9JBBcPabWhT7tjPw8ejE5PZ0vpDwQO7s8
         dkcUPOOQ2Dowtuy4qViePJ3BCz2ifwM9dUL5PMWfXDyGDkU8MZ6CPIr24TyLhV89
         Dgz8PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgUtsUPN60IbwPwS47fQnBPOVyxTxoyuq8
         wU3oPA2lRDzOuuc7MluLO0NVfjt9/BM95EOqPK6akTzEJoy8Kc0CvCgkVryPpoK8
         SH9LvBeHHbxwXvA8zfvWvKvyfrkODa+72bNsPIIf5DzXptE7EqZuu6Bk5j3EFe09
         K7OWPav+VDzJCJ48frRhPEri97yXkMM896RfPBadoLtiO3s8USXWPLw5pjy/9aI8
         CuUJvfbbsDxDxs68UXqNPdkSCz0YcH08rOMMPbXRpzzlaMs8xkikPFqws7ymxgA8
         oWOMPEzqyjw8o6M861gPvbX6sjzlRwC9wgBZPaAKHD4dooE8ZkjcPHqsHTwvPrE8
         REBmPPvCvLujnPE7H3DEPEIAgD3r3RE9NEO1PM6NTzzBK9m7vBK0PHoBBT1zapQ9
         g08APQ==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgmFEXPHwBI7w3zis7EaVVPd+t3jxkTu+8
         lha1PDmjQjzbr7o7y8K7Oh7TSzuTCtk8W++rPOvXHrx0UIm83ggkvJttTLwg8Wu8
         Sdw7PAUBez19Or478H4DvS8Pqzx1BtE8k6odPLgGt7nZO008d8LGPDGcST1212g9
         OqO1PUyTZjtnDGY8xrNRPIzOBzt4SMs8Nl5APEzFgzoudJA7go/MPMPxNj2tqvY8
         xPIIvccqujy9v8m8IimuPdkSCz3nmqw83MDfPP68jTxjXb487rlkPF7p8rpMSSY8
         wKu8PMV+Cj2yGew8nHEVvb9ZDT1ehgq9aTpgPe2Uiz1pZ+k8XMEWPdGPiTzp2KY8
         D7M9PNbVzDu3Pmg8T5n6PM2ovz3mNu08zLi8PFSPRDxHwqu7xPrJO548wDw6FZM9
         mOXDPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgGWe/O1+SULxUHQs8df4MvMArILyiwBk8
         ty67u/SKQTxVeru7eQolPM3MSTyzmZK7wmj3Oz1VWbwpqom8AMNQvF6rbLyx4nG8
         ZJ9FvDIpVrwUdos9IMtku4GO07t0wG27WbKQPE452jrb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrwNXso8FWFDPEkehjvzwi+8suMQPAGPBry6RGE7cycIPCdTD7obSwO7
         rxDjOv8Sl7zMw8O8IVPzu7NgbLtAj5c8lVm5PHiQPzwFmu27bF6APOMFFLuTJZA5
         RctuOUOdWTks1+87IWtsvMsvFrxyb9q8P/ATvKd6nbvobZo8kKdAPE7G8TrZFgW8
         PPFYPMUqX7vZU3m7ucvDOpvAErx9S6I8IBOau9ovkzx8yLq7dQfKu2j+2LssQAy8
         foOAvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgpJegO32bKrx5H+A7VT49PeVyxTwFeRW8
         K5q4PDH2HTzEKhK7mKjEO4bNjzuxC/I6ES6+PIdvFLumJ4a8I3U9vIHANrwgTGw8
         +0JgPe9CirzgG52709wevEpG/Lt0wG27geKeu3Kgsjzb+r+7d8LGPEUAkD37GdI+
         XPgfPRltdDvLT9Y7t2RnPFNVyDuCKqs8j/xVPJggfbt8zJM8oN7DPHuSXj2tqvY8
         4unWvGS70TyOaxW7bsnEPAbFhD66wWI8C+hXPLKjoDy3bLI8oPZnPLFr3za6SeA7
         PFimPGaJJj2j5ho9URBLvYUtPj3e6bS8slMCPfO2Jj4HNxc9NEkIPTtBYjxrQR48
         psR5PMCS2LtInfQ8BjzzPGpbijw9SYs8yRPWPPviGzyHj1e7Ltfmu+dzzDvApTM8
         yLOzPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgKWCZOzVmJryXZN079dbxPNro9zz40Ai9
         cTXZPCHRDjyyrcu6VAS/O3Q1BrpS8wi77KelPGJPgT1GY4W8oihMvA78dbw+xYi8
         gXVZvJdekryVwUG8VrjLudI2O7zEySu8vqYrvDGf9Dzb+r+7EqZuu4rL0D3l3zI+
         BArbOzvzUzw+Vc48fHI8PCtGBTyjKOY8kbAQPM1Xv7rfSci7KochOsKPyTtaZ807
         9d11vP1bGz3Qz3e8ueqRu3kG+T2vwz07LPKqO+4YTruUR9M8d406PGwYLDqQvuG7
         d+eAO83VlDxUpXc8p7SwvPxhHj2ewFe8+M4qOK9t1T3tvNs7wW0MPGfrVrkkYbI8
         RlsGPIyTxzoqM+e7JymON8QLkLumJO86WmjoPPqAGTzLfUe73Kaeu/+4uzqTc0a7
         MFStOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/SM2vP1MhLr5GC48VXmGPGgvFT1asAS9
         gnYDvCjsl7vs8bG7R15GO00hAzw5cv07M6v9O1DiTry6spu8rihgvE0jZbyk3Xc7
         +Xy3PUtmm7qv//G7WEyNuo7nmjsqplM7FIqEu2MhgTzb+r+7EqZuu/zqZbuVyQe7
         dfsJvDD+9DwCxFI8qKw+PLeYaDxTZym8LzSFummxoruKMUs7wCUiPIDLJDzm/Jo8
         WveIvK7S1LuIZQW82Moou7NgbLuqba88shQhunAZJjxfciu8Tpy6O58Wkbp3/iC7
         UkxRO8EBATwE2mw8f55nvL8ILLzLa667VeiUu6P6YboimZM8nv+XO7J1ljvEhU68
         7ov0u3oN2zu+ZAY7zoBOPHOqXbs0Vvo7uiKRuzOE1zs7M2W8UmcpOxNcvTtkzBu7
         sZG7Og==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgvdVNvLO3fLzekN48u1crPOo3rDwy1gi9
         0oONuYJyhTwmdeO8qKbGPN/m2ToGJaw8NBucPNqGhz2i55a8GZBTvHlAbbwUxoS8
         6IBmvJYDp7zprE68sZSfu7aST7x0wG27kN6dPGMhgTzb+r+7EqZuu/zqZbuVyQe7
         dfsJvKiyzDwLANA8oOKpPKH1pTw/8UU8PA+JPEnOdbwSKpQ8JI+yPGchIz12Qw89
         +H0gvc9Agj21v2y8wtZcOwYarD2J3p482V7cPN7okzyLOJE8xBmDPKrVv7uEg4Q8
         4SujPJq2HT1+dx09xL9NvQcOhz1NTve8HalFPC9Rej1gDQ09PC0CPWYmizx8LqA8
         R0w5PNMa6zknTZw7d4thPHjKBDx4bcQ8BmNCPN7QkDye4168Wyz5PHJ74TzuVec7
         wayZPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgC6gmu9UrILyUzk08fQnBPNro9zyAdd67
         uowpu02kuTunLBe8q8W1PAlLsrsdZxk711+RPI2l9bvav5a8l4ZlvDfIbLyZ8Q89
         H8syvPuv3bvUoJU8Qiy2u/AegrsGmcY6Ny9FPGdDYTzb+r+7EqZuu/zqZbuVyQe7
         8IiGu2ftizysrYe7BHenPKH1pTxzWIq7uc+4O/tPLrxXj9k7ai7mO5fwLTxFx9Y8
         o3/TvPoUAry3MS49kHP4u7NgbLvxiQQ9hbSTPGtVGTwY2hm8DD9JOhI+mbuuCoA7
         LIryO/3AJzyaIGY8cKo2vArUEbxwaYs8UOcMuad6nbvtso88FciyOwau3jvILia8
         L9jquG63lLtZlge7yHApOc3Oc7uaK6k8op9huyl9jzucASe8sQQMvACQCbyFPxS8
         ek+cuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgjfDHOpfYFry+ngo8zEa3POqDczy+xbs6
         AtYUujjGqzu5aq27ujj4PAmObbu2Rea6bsHAPLMGBbyptZC8a5jKu0xFyTyGyWc8
         jHE3Omg0l7zznW07v87ZvFjjHjyt0Uo9u1HmPJGK/DvZO008d8LGPPzqZbuVyQe7
         ykf/unD79Tthgb67okzHPCURxzxcnUS6csSbO7dI37tmoJI8UeaJPF61xDzuRwo9
         o+KLvBv1bLzW/l08N2wYvLNgbLvl3/08nWjqOxnbkDyHo8m7ORO+O/JdH7wHOZg7
         18DhO+H0oDy8lxM9vkYIvaseiLy6Fc48SFPyu6hGFjvVOyw9KeuFPFUT6Tu+Vwa8
         Rj6uO/Mk4btuEgs8aeUPPAiL3btv1oM7fqVIO7ifpzsLVN67Yx27PHTvtDzzgvi7
         YBwHPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgc3aVO0TsKLztHOY76BQbPeo3rDwmEeG8
         g2q+PPAZEjxtayG7QdIQOYR9g7qD1J67HV6JPCKldLwQfZ28zhBCvP4RaLzjlo08
         AwuNPbjYCjpYCde7IMtku7jWqrt0wG279NI4vBOhkTwj0pg8EqZuu1ULkDzl3zI+
         ujn5PC1omTtZuYs8wmsFPOd+DL2ZncU8FwccPAdS9bq5ezS7s302PNHb5TzZytI8
         rK0Fvct3lrwbo6K7yvSOPH9iKT4Qsiw8aWjSPDrAhzvxp5o8kuxuPGVb3bs4RVw7
         D6BJPBCDyzz/uN48SxZAvWfErrx/B7Y7lHWSO7cCCz7uHPI8CYYFPd3+HjyGW5k8
         0dMTPJStmzpmUM06guy6PKgiFj1CYAw9uULNPBSXFjwjZlG7BByhuxIsoDvBXYc7
         cCiUPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgklGQO3l/JrzwYuU7QxToPOVyxTwgUwi9
         n/DVPH6GCTyPZg27+EaoOh4m9rqq8hW7t4V4PAXrV7zVV5G8AaZWvCLrZry7c3y8
         /ehIvJlM4btkU4Y9sizcOtI2O7xbsw+89NI4vMMgojzb+r+7EqZuu17OdD3l3zI+
         fZdXPLuLJTzVW8o8LAEJPAY4BL1SFuE8tvAWPOTC27p2Is+7EMEfOhsk7jtaZ807
         BiZ1vCnnTLxeHFk7EkkUuyy+xT1fOEM7qngsPBnjFbs/AIs8gIFYPHM+qLuo5JI8
         OXqZPG9K2zy7EQI9SCpIvS/roLwTyh48HUGROxEN1z2LahA9fB8QPVskjTw0aLs8
         mUADPGZqsjrAMhO8x3POuoqgsbooOPc7V3EMPG4Cijz6PZi8LcUZPHrsZjwzo7e6
         OxbOPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgqdi9vN81dry56RI9df4MvMArILyiwBk8
         xJHNPIofqjyDdYO9TW42vKUJO7xBdCa8P9SLvLyEYbr83r87k7hiu5zshLuJGTa6
         LuD3ujMgeTzTbJq7yDNhPNI2O7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryO+JS8tsXGvEri97ye3os85puUPPmVY70relQ8Mn2buzYmNruPoI07
         Niv1u80v3jxFcCe8NH4vvLNgbLt4k+o7cenNu4fYKrwzIWq7YoY3PLxy/rzjNL26
         JGN2vCAGFLxpmNi7kPKEOyzwmDyitZy8BopVvKd6nbuI9by70zKAu0ZqaLyId4Y8
         A0ekPDwdWr3Mtio8S+hsu4SpK7xMHMe7aMlqPAe/jDz0hUm9th07PARKbruQPSy8
         xO8JvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgvZ3hvN+DirxYdio9X+fLu1j/bLs8Uwi9
         rpXIu6D/dDzzwwu93tYEvN+SL7zgZiq8s4r6u0LyX7w/3Hu8Qv30u+8HCLzqnoM8
         7J5SPayxuTuB5hu8+hIjPEpG/LvhOee7vqYrvFXeGrvaX405EqZuu/zqZbuVyQe7
         dfsJvPD3Oj2V+Lo8eX6JO8fG1rwaIBE8AciXPFIhhrxV0+08R1/BPACpwTyHo/48
         Vn01vVGaprxRQbo8qvPJuQQJEjwHUxk9+E/5PNhBzDxNEKY8+65vPA2Lk7sYgwU8
         G89+PPmk5Txpse087LktvS0IrrxUzIs8UY2rOyWoET5dj9k8usnjPEjUQTyRE548
         H7A0PAivDroE0gY8ddqEPHjKBDyYusA8JOCRPCKrcTwQygK8DG62PBp/yzzaUC48
         VUCIPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgR3WnvLjcXLzrkAI9u1crPOo3rDy45gW9
         9efeuxdfETxSKKK89v9NPfocjzuBX1c9Jk3CPOGw1zuWe6O8M1tkvBLMerwloIm8
         7IZpvFQzibxGtV09VrjLue7aJrzhOee7k6odPGdDYTzb+r+7EqZuu/zqZbuVyQe7
         dfsJvKiyzDygBso8BkTVPESrtbxYzOo4kuhAPFMO/LwZfWk82NXCuzYmNruDsxs7
         06/yu11IAjv97Ei8UT0lvLNgbLuUEp47aJylu/k27LvoP5q7JV3zO2gF0ryJWGu7
         LF6PvEzxIryf6BS84+bPOwHvbzsfRnG8mqtSvKd6nbvNi+S7HXhFvHboi7yB4kK7
         9xYnPDBwwLwOSlk8Qh0tu4SpK7xcQrY70g6/O9sDTDw22A69wz6DPPtoF7vEkyG8
         6aBRug==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgR4SQO62hJbyaYOM79dbxPOXMIT0uZQi9
         fgPUPD4nBzwR9gG7sXSOOye8qbrZf+G6AJiLPBaoZ7ygNpW8tSJevI3ZbbzfEYO8
         +bJKvGoeFby/8I09VrjLuUpG/LvEySu8Kv9FvEnPCj3b+r+7EqZuu0UAkD3pNG8+
         BlOUO+tIlDxwMsw8N6QdPIIdpbybJdg8fZ4ZPK1L2LrNvFm7cTW5O9XWjTwyC4s8
         ZEiFvBAGY7x4dBg8wtZcO2InFj4fbMs7CDbcO3ZWHzoqB3k8rdUEPPe9wbrdIUc8
         70FmPHaasjyag8w81ckNvUwc6buKJtw6m18dO5cyzD1Q+Lg8YdjfPLQpQDxmuRQ8
         jyB9POmr5bu0arc8o9vePNTuGjy+p648j6rXPIjVGTyHyFK7v8n+uw97T7oiZ9C4
         xcXOOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgWXAxvE1XSLxwkbY8X+fLu1j/bLs0Cwm9
         voUPPcQbFDzMQSK922P+u9wfCrzZIiE62TgYOwIl0zwaBwc7hQEbu4a19bueEwq8
         +KUSvBnpEbvUBSa8MscXPM4AgzrEySu8Kv9FvFXeGrvb+r+7EqZuu/zqZbuVyQe7
         dfsJvPD3Oj0DlL88/HC3O7IdWDhotNw8SiWOuwUvq7xpSz887WBRPBYeN7kOWd07
         yblxvKb8+DvfM6U6Ji/Fu7NgbLsbzFY8Hbe7PNY/izxKJWw8FL3xupH9mLySGZ47
         kxJdO26To7vecJy63OPVuuPYKLzRBWE8T4z7u6d6nbsDNPY6EymEPIQe1zvcmsE8
         VaoKPIuhC70pZUE8ljyTOyeFFbz/vX88kJW4PHnPTrvGFGy8LDKfPAOmmzwiZ9C4
         2XbaPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg17nHu3hx6zoWYFo7gWJSPOqRCD02swi9
         i5hTvMobszq/KG673p+dPEt0pzuzKYe7fO2ZPF9wdrzurXK86C8LPsVBHLwr/Wq8
         I45hvIOioryUBVm8SBo7vFlWAz3ILAk8mIPPOqhEHzzb+r+7EqZuu/zqZbuVyQe7
         7T/Nu9bSCD2WRMw8Tw+mPLIdWDiQgOu7yoJoOjbQd7tyEeI7ToGIO5JFtztVcy48
         N+GYvAvlZrwstEu8kHP4u7NgbLtEBV88PGx/POwp5jsh90u793jFuxDPlDqcZ267
         g0qnuwY/djo/J1E79j0gvOc/W7wDunS8+BSAu6d6nbsLk3M7jFBSO+3iRrsbuGy8
         7g+PvFJVCDx6/Ba8GOsMvGwgJryDgGg6fVgFPLC5+TuVEB28hfcbuiQS4LoebTk7
         V9kPuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAghWGnvPoeozwKJmq7df4MvMArILyiwBk8
         vo+XvHB4iTtDsaK73xVHvBrpT7xSNmC8/6vVvN1LV7scx208HdQhvI3hyLkuzUU7
         1uoIO0xfMDyJuA+8rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grx16228aKgPvUkehjuj3228/sNfvJgIzzuJeB664771u6pXQrssJXA6
         nyEtvNKdPLxU2RY9NH4vvLNgbLtZMkk8Rkc0POGGxbu2cYa83SStvHGlPTymfiO8
         NQZMvJp7Mrzt2ha8f4f9O7LO7rvjPQ48WSBLvKd6nbtee+C7Ek2COyrSuruDbJy8
         40TQOuTeBLlAJIC8+iyrvISpK7wkPSa765opu7O+XL2xXN08HCU7PKdvCzzePhy8
         3MUbPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg/eWrPGnHGrzUNQO8df4MvMArILyiwBk8
         SLkEvNU6Njx0ZLE7gcclvAOVQ7zVpkO8r1CMvObxZzz4L0k8GrQyvNCOY7yYRjS8
         1iEEvJtyxzsxZEk7rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GryISQ88QK44vLBhJjwb6yS8+344PN3BtbkhJSy8GodUvPzaP7wxJ2C8
         7mVqPD1gzjyVLbO82KmHu7NgbLtlimy8zlnCPG1fH7wbXi28MIcIu3dmvTq3Asm7
         E8ERvG6To7tbNdI6BZ0Nu4jTXzwoQmu8lw6Du/u5ObtKTp47f155PIScpbukuE28
         zQnFOaD5lTtPei68Cs08vGav87vYoWA89B01vMBQODydFBS7rHIMvO7XMLwzo7e6
         EXW0PA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgMiQru5AaR7rp60c74I7UPOVyxTwT+cK8
         P2JqOwesYLx8G7I7hlf4PJ4rCT0QwXM8Se3bPIFTAbzYa168/WhBvII5cbxmOYe8
         DnXfuxA0Pz3D4sc86VXRvEWbEj0UKPs84EvsOyEPEz3aX405EqZuu/zqZbuVyQe7
         ETgbO1eiOzxYXps84DfaPB7ahDwuU8s73V5OuzlKzDvK6LQ8ICnxPE+aET3Tse48
         1T2OvAN4WTxN8By8aO3yPLNgbLvn3ak8LwthOi581TxXHZU79eNnvOssOTzQPVg8
         3nWKPD6SqDxb6pI8o6luvH2g5rpQ7QU8B11UPKd6nbtXcII8w/WbPPSKkzwuJiI7
         XAVlvNoJAjwtmII81CyyPAMBJjxH31Y8oPfTO2DVcbwCtpQ8I+zyOxF7PTxX+Ug8
         FmlfPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgDgXvu+irLLyG/Y48u1crPO/8kjy23Ti8
         uvgMPRgmZztgldG8DwWQuunjQjw2cT49np4cPGSqCrzB3ZW7UD8wPICJrDxdjU47
         JRgDu1vD5jquVj+86UiUu3i9wrqYzfq6T2NUu7gGt7nZO0082KxVPXMyuz1212g9
         fZdXPMl9sDzqqbK7kKzDO1NVyDvzjfo8CBvLOtCRwrwVzHk8WdGFPJYfAz3FDoc8
         7xSkuurLDzsxbO06HlaePCy+xT3nSxE8WyZUvDldQzw3nL487+cLvB2Ni7ydJZc8
         C9aEPBQ7Ej1zMX485iYiu5xmQLdhINW7/+22PJuzZj2kMpE7Re6tvGPXHjwhFOw8
         njEwPAvTGr3T0IG8xtmVvGwgJrye8qK8cuKVPHGwmryc26s7C0tZPUiKTz112XA9
         p8uDvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgSmLbu4rzKDzjE6q7aYZaPdro9zyN9cm7
         6fQVumQ0y7w3mlc80k64PO/wEj2TSqM8uZb2PAjaQzvPHla74fCcPF34WzxbDgO8
         PCXiu+5CPbw1JaO7pnEsvcF+/Dx0qhk9dUiXPD8Ndj1+0TA9EqZuu+ub5juVyQe7
         vXMFPcPVjTsIBCi8a8nQPB7ahDxTeMo7tSuhvNJgOTy2hh89fYcsPVQyiT3jPxM9
         JONuvEd7RjxQyya8cqVHPXOjcT327Ck8HFU/u2xJEz1fsOM7OD7gvFF1xDwvhxo9
         3GITPbofbT1gnBE9kA1avOk6ejsJVwo81ZQuPVDHbj0mN4k8of2gO9L6/jyc6i08
         6/bmvPmJhDyBHT098FdJPT+efj0O1hC8DTDqOy05j7yTCZ08tNyTPAxdoTyPIp88
         ddIfuw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgQk4DPA1tpbt5iMi6EaVVPeo3rDwmCSW8
         PyQyPAfiybp+XDs8mkvsPDlx0jy/7XQ8vOITPf8IhjzeVGm71PiKu3pyCbyKF0i8
         HTC7u8/5ArtMC9Y7Eq4wvSE9tTwyQyU84qCxPGNmhz1H69U9OvyjPfzqZbuVyQe7
         2lNDPbz6sTpura47Y2v3PB7ahDxQ+Eg8NlPTu65hhTwaycw8KtAVPcJTPz263L48
         BbrCu+Knurs0PsO7Avw2PQQJEjwMLXs8xh8nvKcb9TzpwUs8TZWbvCuIkzy0ims8
         iD+rPNzpAT1qE7g8D+iNvFB6RbwAxxw8k1O0PHxqEzzEgKs8+5R3PBfslzxP7pk8
         xh1Kuxg9L7r+1Qk8QryePAMBJjyfn5c8kS8KPHBGtLx7jdo8kaXsO5fHZjxWSn48
         Fd53Ow==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgkpA9O8aS9rvEPLQ7df4MvMArILyiwBk8
         mTCUPOuYZLqB18E6H+0zvKghRrxV4Dm81v9vvBpZ/7oDRYu6jfOLu3OK/bs3cwA7
         47BWOuVriDxLbVG6rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzmcoC8O6v6uh7ahDwULyE8AiCvuukliDiN3Mk8TUyzPApRDz0A0so8
         iXY/vKhzTrxfs8O7XJaXuLNgbLuZHQQ8nMPJuXxxyjy9/DE8SOSEvGNUIzwf/ak8
         ijiUPKBTyTzddLc8ljuhvN4Ke7yf5ZI8zV3sO6P6YbqjuIY8nhpLPCUwijwBSZI8
         vKYWvJQ/4Lr39q08OHXBPMKC/js4nJE8+y/KO+NK4LtWbEU8XomPPGgUlDyIWMc7
         nOpuPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg7pdBO/tAjru/kgc7BjyQPOXMIT1UJwa9
         aZiOO9lhmbvjKo079+wNPdzcIDmSpmE7R4vPPGSgfLxgkKW8zgInvM8zDLyQbF08
         AdzIPU9pi7xYWVO8uvmmvD7hoDxvhnk82PPPtz8Ndj3b+r+7EqZuu/zqZbuVyQe7
         fZdXPKHa+jzJtsE8lGXTPB7ahDzln1s7FGzZugrfxztlHbs8H3vVPC179TwqNR89
         JrEiveuRl7x2Xs87OSerPBuVrzye2w49anPdPB7MyzznEG45U9uWvFswpDwpIqU8
         ZxK4PFdGpjyJWqc8J5SlvKmGmry9AU48BQ8FPPz3STtMkoQ8AoSNPAGDszzHmpu7
         d4+GvOGntjz/mS88zai8PLD2mjwDtXE8IR4EPHts+7unFG0876VKPHybejyIWMc7
         X2qJPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg+eW5O5PSKrtqPwq7ppn7POVyxTyzH947
         oPruO4/F07t+zS88eT2iPBKl7DwyTBA9vKq4PDpGsjti8Be8wtSauq0WSTpIClQ8
         bKsSvNIwVryqEpU6aUlovPAegrvp/6E7EOB5PFXeGrsj0pg8EqZuu/zqZbuVyQe7
         +3w6PYkiEjzRqZC8J7GvPKH1pTwQ0Po7dywbvKKqkjwSYIM8p+liPIx3tTxuzs48
         6Im/vMbo6bu6GSg8TEAyPLNgbLvjCOI8GwkoPMXLYTyQJ707t2lgvGOhgzziGas8
         kmGbPGCC5zzfzdU8wIBxvDopZbxwz948jc0WPMDUrjtS7Jc8UMMzPKe1pzyQsEI7
         gftcultRcjuDrfI8MubWPBqKKzyIwVg7cmpXO9EU57zI3Ak9m7YzvFP7I7zePhy8
         THyIPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgMHhcO5gcDTwMJEW8ot1YO+qDczy5Vwe9
         NKokvMeaGrw6Yto7k8Pfu5D8NDp5eQu8xpuzu9JWVrxkSUe8vmEqPEg4hD1Fcee7
         OnDluz/WgLzy50m8yEyzO0pG/LtL0lC5T2NUu7gGt7nb+r+7EqZuu/zqZbuVyQe7
         dfsJvIzWDT2b+r08jI/Fuv8BhLxyahG8KNGTuYaGlzuBvCS8sKE0vNyREbuDsxs7
         uXpxvOPahry1M1S6UT0lvLNgbLuggjo873uIPL/ux7tDtki83TJ5O5IphDvtrnK8
         Qil9vNS2K7zdYy683YrmO6YCirsZMIM6nEY5vKd6nbu/2Qa8Nioju1iwMrwNl2e8
         +TodvNmw9ztTDjO8Ce0avD4OG7zehjA7Crdxu7aXuDxO+X67QAppvLr3obyq6Ca8
         +c1yvA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAggd4AvV5cZbwtnis9df4MvMArILyiwBk8
         5dmCvCZfujvv10u8BHxFvNdTTbykA0e8LQbJvJjJHruS9JA8nU7eu9u79LtQ3jw7
         sJLEu/Rznjy3Ag68rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8Grx6PLK81sYZvR7ahDwiXIq8QKtaO82xULyWbSq8qrVNvPzaP7wxJ2C8
         7mVqPGTGKj1LOV28b/wavLNgbLtlimy8wMV5PBPHa7yELly8VKhWPMgD4LsGumC8
         Og+KvFJ0fLx8gpS8WHGkPHuD/DwVH7a7uSZIvKd6nbtqs6W8CJa2OrDqhLxV7Xa8
         3prTOg9hC7zo3Iq7HOrmu/hyCrx5A4k8f0+PvIwpODtcHUu8gI8BvGOrLLzEkyG8
         qrRePA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgWvsjvag6KTtztgE9df4MvMArILyiwBk8
         VhRevHV8g7vkpxy8YFq4OslSpTzM9SW8F34FPPQtQrwHSIa8frcyvEvurzz6yBa8
         gBFCvOC/U7x0hg09t4IkvE7OMrsqplM7TvnLPE452jrZO008EqZuu/zqZbuVyQe7
         dfsJvBS8GryMl0S8qrH5OyURxzz1PIG8pZ+puXK4J7x1+jY6vZuyO/zaP7wxJ2C8
         7mVqPB9QjbyX+Yy8jbsQvLNgbLtlimy8WNBePHATBDxgpUC8uTGPPGvSobv8DUe8
         /YVIvFJ0fLx8gpS8WHGkPBSNHbw6pbO8dH1JvKd6nbtqs6W8NyrQO8cqGryCtYO8
         InRPO+lp3LsdBT+7oeOluieFFbxxrRM9Pc96vHcsIrtiFTG81deaO/hYFDwsQAy8
         DCFevA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgxxhZOySJCjyprkG8l3mTO/QNQTwaTwi9
         0sXUu1+oXLz4UkY8qcn2uz99pjtm7Gi7JNgQu0YvW7wky2C8cLNJvALAHLxrX9i5
         N/GfPU0rCTy5bxu8ITDVO/Aegrt0wG27h3oevLgGt7nb+r+7EqZuu/zqZbuVyQe7
         YaFcOYrT0TzS16c8Ik0Nu/8BhLwnIb67QRuRu/pgFTx0dSu87v0TvBeYwbpDkp07
         N8BxvAjsZ7ycICs4kHP4u7NgbLtmzrc8AH0yPGuv2rvxvB+8u9dmOs4f5zumu2O8
         F11KvErZuLvB5de6sPH9uarbDrwKv9+7hh4uvKd6nbs5rV87my0Xu9OdG7ww3Ba8
         OUmavCObgjzGMVy8q1aJvGwgJrytP9e7dKx4u/nmeTzsN2a78x0VvAMzWrv3McO7
         ptFbPA==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgrpyhO2RyGLxrsrg7df4MvMArILyiwBk8
         KpmDvO4p5jvptLG7ulhCvHIgU7wREEW8c1W2vNDm5LrXOHY8uWeKuxeA1bs+ehi4
         vHIMu3MJEzw0GnS7yDNhPNI2O7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrxVCai8dVWnvHroZrzzhXO8MSHhuo9EwjpxGi68+5dzvPzaP7wxJ2C8
         7mVqPA7p07vsu5S2b/wavLNgbLtlimy8CGZTuwhIPry07F+8fs7uu7ohCzxIh3+8
         S9yTvPuUL7zYACK82pi6O/FbMbwbVYk7IeVIvKd6nbulhpq7m0rQu/CRcLzpSRu8
         h92LvDJ2bjw3UDG8BPWDvGwgJryuexK6N8hovOraAjzinIO7sHw2vEYYdLyq6Ca8
         IMEqOw==
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgdbigOy2lHrznnsY7df4MvMArILyiwBk8
         fFOFvO4p5jseeba7E4VBvO/GTLwakUS8iXa6vCtwLDoy7Gc8sukcvHXkiruBNu66
         C4WIuoWHMzylY527rNlmPLaST7zEySu8Kv9FvLS1Cbzb+r+7EqZuu/zqZbuVyQe7
         dfsJvBS8GrzbVme8ExzEvPbMRbw4kZK8jRkAPA/yrLuMGI68lO7cvELCObx9NVC8
         VCHkO4S7Xbpz1o+7NH4vvLNgbLs4Eae78+ievJWk2LyGQ2y8ficou1wssDuc2228
         tn+IvFzTGbwXjwC8Hf5HO++gQLwlZAa7gutFvKd6nbs4sOW6GOL4us21YbyqTVi8
         SiPOu/aK7Tv8EyK8ujqDvGwgJrz4sgK7L0KUvIqIDjxg59m7hdpAvE1zobyq6Ca8
         KIdXuw==
   decision_functions:
      -
         sv_count: 963
         rho: -1.7245172381313231e-01
         alpha: !!binary |
            ZCAgICAgICAgICAgICAgICAgICAgICAg1TVqIJiDAECELf1rha8KQCaoZzNoMv8/
            AAAAAAAAEEBQiQiDZWzyP2QrYvWp+/k/rTfbJYSV0j8AAAAAAAAQQAAAAAAAABBA
            zU38zv+T6z8AAAAAAAAQQAAAAAAAABBA5IYO9CgiBkDZjvaXQyT8PwAAAAAAABBA
            a7OLV5TS7j8AAAAAAAAQQC+4Z79QsPk/tQSs9c67DkC0rDps1VkFQC73fw7PuuU/
            fkC7erer4j8AAAAAAAAQQAAAAAAAABBAtwUZ3tCEuD+2lOD3i+/4PwAAAAAAABBA
            AAAAAAAAEED6Dfuhsn/kPzw3JLv1PgJAAAAAAAAAEEAAAAAAAAAQQKIIfDASHw1A
            SqmnnknIBUC9eeYcaBPwPzemrsSh1fA/Q1z7dp/buj+9Xblb4UwAQP2rvT3xU90/
            MyUz5TK1DkBIa6XvEkOOP10+ThzU03k/1CYi38v7BUApY2xJ1yr/PwAAAAAAABBA
            JWv73MMW8D828M6u3gACQDdrOaU9XgJAuKXCRdl05j9fU69NuVHrP2Fx7FPN1fc/
            JbR6MpwQCUBMOF2pyOjVP8XTQtmIIwFAAAAAAAAAEEAAAAAAAAAQQNe5o0Xi/gJA
            PCk5nJ5r9j8ipT8rP8jAP9Qym8UqAQBAAAAAAAAAEEAyTHjZiU3xP335upn2Qss/
            Iurx4lge9D+mKIDsAFH4P6prkW30utc/wtqKJoIJ4T8AAAAAAAAQQM/8QJzQoew/
            32lK6iOfAUAAAAAAAAAQQP9th6L5mtI/lxKx07Hm2z/iCIErYOMIQKmO7nCoyglA
            AAAAAAAAEEBAyKA+S8L8P06CkhykBf0/jtppFu6j+D8AAAAAAAAQQBDgSwW8fP8/
            yLCX7IBh7T8AAAAAAAAQQCZ+9QXa4tU/It8v+iSm9z8AAAAAAAAQQCCb+pgpswRA
            AAAAAAAAEEAAAAAAAAAQQAAAAAAAABBAxvuG5S6uDkDXg6na0T3LPzCDRN8W3aU/
            PFO6w4340D9EJG5sT4jnP2lgMiGfou8/AAAAAAAAEEBfQFWe0IT9PxeZbGYt9/0/
            CMat/UN5+z/dP3XLnUngP9rjf+Vr7+I/ZmeyAv4Vyj8uxIithJIGQGU/lfj2qfA/
            AAAAAAAAEEAMX12nvUrTP0Cptvz5PdA/VdM4xfqkoj+I1UnyUvXBPx6t1lXzdOc/
            AAAAAAAAEEBWLOKhiIn4P1D9qHdUHw9AAAAAAAAAEEABTOu0i1IBQAAAAAAAABBA
            jmNmqrFqD0CJjd2FqHkDQBxMwQPkgec/AAAAAAAAEEAAAAAAAAAQQAAAAAAAABBA
            q5ypecsJ6z8AAAAAAAAQQBuwQ3nio+E/yqZRffoF5T8wBkQOHRz0PySu/JK8EwBA
            wZAvMPE50D8AAAAAAAAQQGUMZLEbkfE/1mgRY1cFDUAAAAAAAAAQQONaqWGYLPo/
            IsAXBswmCEDxrZnheWL4PwAAAAAAABBALmZ0Jpp84D8AAAAAAAAQQOW3Sfxrgvk/
            TOEd05XdnT9lycerpoPgPwAAAAAAABBA/cplte6x/j8AAAAAAAAQQD3ABrCTGuM/
            lu38pWII2z8AAAAAAAAQQAAAAAAAABBAAAAAAAAAEEAAAAAAAAAQQAAAAAAAABBA
            mtKDpvvS4z/QPk3BT9H5P/BJQ08/mug/AAAAAAAAEEAAAAAAAAAQQGV0z0voGOQ/
            hl1tAM+ywj8yJVW4/GimP/W5UeNvYP4/AAAAAAAAEEDYw2454GQEQDZF0XCW+Pw/
            vu1BTsCt8T9daWB1MgPCP0YE0fD88OE/AAAAAAAAEEBLG2Jgm8DTPwAAAAAAABBA
            AAAAAAAAEEBVrHTQaXK2PyLGuCd5M/M/9Ev/scs+6z+/vL58zcvdPwAAAAAAABBA
            poJwSevnAkARJhYvCIcHQMQ++8H14PA/o02MFzed+T8AAAAAAAAQQAGZAW5ZbdU/
            X2Wnewse1D8AAAAAAAAQQDRTi9JoN/Q/WQou85pn3T9t5t+qxUUCQCvsm1qLEOA/
            wbC4Wjt+7T97/UNyzZH5PyqBelBuk+U/TV34CTs1CEAAAAAAAAAQQKi/C1Wedfc/
            0OPVTskSyT+hoW2yrZHJPwAAAAAAABBA+6G07V4zBkAZ/teEIF38PwAAAAAAABBA
            AAAAAAAAEEAFdtso3LDcPzMGUWYRsto/zctqYNmTAEAipUMc6ykCQFtILdVOfMw/
            Pv/rAyPjrj8AAAAAAAAQQLQlNrMhnfA/TCDJaUuh/D+ARYwFPfjJP2LLOXcfuNQ/
            AAAAAAAAEEAAAAAAAAAQQE1MGG85zuc/2TO0wS1p9T81SnZe5KQLQChM2fbDLdA/
            AAAAAAAAEEAt1YADOHwJQJRdhXOoBwJAAAAAAAAAEEBdKevO0GYAQHsm394Z1f0/
            vfN0RrW1+T+z52O1WhK7PxiU2kpBN/8/AAAAAAAAEEABZDgRLYDLP8dTgtkRYtg/
            QIJLa19IBkAOIhA7E6H0PwAAAAAAABBAAAAAAAAAEECfQ0MLjLj/P8zO+QMfaQJA
            Pzsuzwua+D8AAAAAAAAQQAAAAAAAABBA4J/XchF9tz+5HT3Zs93uPwAAAAAAABBA
            AAAAAAAAEECDLzLJoxoIQGvkVZbiAQNAKbDGu55I8D/VWDNZ/wwGQBjy+1ZZMQZA
            lRXOn+cwB0BypRct2ob9P8pDRt8G5ANAjhWxwc79AEDG1wTEvtz0PwAAAAAAABBA
            nGWJOIIU8D8AAAAAAAAQQAAAAAAAABBATb6A8Lc59D+M1YhwTzr5PwAAAAAAABBA
            AAAAAAAAEED4pHxA5X/QP/IHix3Ysvs/gsio/RKI8z8AAAAAAAAQQHQ/0NtKPw9A
            AAAAAAAAEED0xrM3HOTsPwAAAAAAABBAAAAAAAAAEEAAAAAAAAAQQJOMdAB4PgNA
            AAAAAAAAEEAAAAAAAAAQQE06035uMg5AoV0liokb7z8Tj0HEW8LnP/ZghnWrmgxA
            CkGnaz7b9z8AAAAAAAAQQG73XaayItc/PZBOavDu5D8AAAAAAAAQQGENtOb+6Pw/
            LShIa1fW9D9mPGgCcLwAQGpa8qJs1Po/bw39fziDuT81YNqvyUfyPwlJDQJBwuQ/
            AAAAAAAAEEAmta/hi+naPwAAAAAAABBAY49hwIaRyD+bxMb7CC/oP3mZmU/BOAlA
            9xgN8FLa+j8AAAAAAAAQQPz4A9qo3/A/SeJN16weBUCp4wTgQfvGPw14L2dcLANA
            +aWaPrSp9j8AAAAAAAAQQKc5O506LA9AjMx5xOWO1j+g1OcR4V0KQAAAAAAAABBA
            AAAAAAAAEEDlPBz5adLIPwAAAAAAABBAAAAAAAAAEECfvjapEUbsPwAAAAAAABBA
            AAAAAAAAEEDU0eLskSLsP/KzmZeTFOE/7zQMUrgt7j95QTC+BdrzPwAAAAAAABBA
            dAl+FUtD9z+yp7m2fNbqP/EQyGXBXw1A9Xiu5NVJ/D+mILD3e+AMQG4lFcUfQQdA
            AAAAAAAAEECcNwSwvKEDQAAAAAAAABBALJpu6aDtCEDxI3fk+N7wP6JfiDJMA/0/
            AAAAAAAAEEAAAAAAAAAQQAAAAAAAABBAAAAAAAAAEECwK9NEINfSPwP/SktncfU/
            1YXiiUf18D++A8PpSfPnP7fQU7WoIeg/wFSNgkRP/T9e+u4s+mYBQIu734CnMAhA
            kQTNh7Yd7D+PbVDQ0v8PQAAAAAAAABBAJ6ijsyDU8D9h6U/pkYr9P4btx3GHhew/
            Ko0+0mPG+T8AAAAAAAAQQMwI09IeZ8s/U81163A7+j+tf44CFUrhP3fQiPEI6QtA
            fZ+Op/8q4z+ULdOIa0bjP7WBO267dP0/krNClIHO4z8yAxd78NXaP6frKxRpveo/
            hou7l6WM4D9LiL/M7SL9PwAAAAAAABBAAAAAAAAAEECNznjBY8HSP9xwEtaELQNA
            uL9L1dc0AkCz4xXb4RP8P57mKrDVwO4/E0GUh+LO8j8AAAAAAAAQQAAAAAAAABBA
            FbLcf3G66j/scMVexY7zP99upnS0JOk/JirbYQI6/D9TM6nbnh4BQGNRb7bBxuw/
            1l/4R4QTuj9T0YE2xrUAQFuldR4wy/A/AAAAAAAAEEAU0YOmWXbxPwAAAAAAABBA
            GX7iU3HP5j/kS+eGOqoFQL8BH3J/JeM/RGwW71BVzz9mEusSrTHgP+NE5C3sj+c/
            Cb5BcwTv8j8AAAAAAAAQQF1R7fAFKw1AAAAAAAAAEEAibIi2alILQOaHS3f8iQ5A
            sI92bSbqAkCDSsEZXcflPwAAAAAAABBA+7Wz9D1NAUCLkbINqxTKPwAAAAAAABBA
            iMpztTGEA0AyU4SV/UPyPwAAAAAAABBAIH/mBEsD7z9IH/N3M2/oPwAAAAAAABBA
            ukroJrHy5D8AAAAAAAAQQAAAAAAAABBAAAAAAAAAEEAl9P3YWhDbP6mcTCgm8uk/
            7snOZEZoxT+nK+k98VTYP4GVbyFvewpA8Ly5e4Ka1T8PAox8PkfrPya1Rk7Ae/c/
            oy/86itGDEAAAAAAAAAQQAiWBJ/CUA1A2F6DpUFK8z8AAAAAAAAQQAAAAAAAABBA
            neFCRH1MD8AAAAAAAAAQwEZG8n0+Q/G/ItNI1ePBAsD5qQgxU4gCwAAAAAAAABDA
            AAAAAAAAEMAAAAAAAAAQwIrX/Wt2KPG/WE0MsNs94L8AAAAAAAAQwBoxQIWEMPu/
            gjU8wHOz878b5sEL8AbnvynRfIdsG92/+ajTzNwi979ud1Hb8+rXv6SCfCmdOvK/
            c/k+EGktDMAKiG9WTmDXv0NnXibP7w7Ahr26bv/gBcAAAAAAAAAQwI1lVY+Oo96/
            AAAAAAAAEMBdKLtbmK3Qv4M9avl4JwTAteWa7nTr/L+ujtdvXWXbv5B6pvazJwDA
            o9DWcTjxB8CdBPMkki/+vzSjWUqdFMy/AAAAAAAAEMBQbXfDptgJwJpnD9iM0NW/
            AAAAAAAAEMB2SEQSVEDqvwAAAAAAABDAiQrx25uN27//2uWxg88OwPI0ZIfK9QPA
            MFBi+Zwa2L8AAAAAAAAQwJ4h59LmWwHAwVp+b8Ewp79CrVX1RwTnvwAAAAAAABDA
            AAAAAAAAEMAKI9tDRZS7vwAAAAAAABDAAAAAAAAAEMCqO4oU8HsJwAAAAAAAABDA
            D8HYhk7p+b/CQhV9hFv6vwAAAAAAABDAdeXRLSY2/787Ur//z7j3v2/NpfvLBgfA
            XUgKAuevxr8AAAAAAAAQwPXdWoYOZgPA+8ZP/wX4k7+rxtUPAtbyv7L0uo1Q78+/
            AAAAAAAAEMCT0FqoOHL6vwAAAAAAABDAOIW1ab88/78dAUV4FX0PwAAAAAAAABDA
            K2JkJ8vP6r8MZADCW4r6v9huMIfKTQ/AribMCMWo/b+qElp8M7/Nv+xsVyS2gOC/
            oGhh4M2m478gxvXh3KHxv8Zwxg5O2+q/W/U5qT4FBsAAAAAAAAAQwBi5NPNDaNm/
            AAAAAAAAEMC4zBeNAljpvzQlHwOsTc6/h1zcAamz+7+wBcy6h3r7v56TXVt6LQ7A
            AAAAAAAAEMAAAAAAAAAQwOslBvjcTf2/RGuKJqqfCMAAAAAAAAAQwNCMdQK4S/e/
            /eT7yEtT378lj/Dy5Z5Rv/XSRMqtOQPAfY1PCea+178AAAAAAAAQwLRDfK5edv6/
            7+enWvWqCsDCftoJUd4EwCrcch3WEda/MdTwB0q/xr++uulNV576v+wIth5jc/e/
            libRSIN3A8A9Pr132bXZv+CLSitKw+C/AAAAAAAAEMAAAAAAAAAQwDLGw9T/Scq/
            m+YTvH3A+b8RvDQaiRTlv+eR7ggwY9C/XL4Yqzlmzr9KE5VD+C7Yv5OqA3jKvPC/
            oHcB3Ix12b8WR5mqBsvkvwAAAAAAABDAZVhshLXqwb9k/yRE+t/dv8FCpDIjIOu/
            aslwqYY08L+QuldMuckNwNmatsgVReO/MfrZRH9v/7/BYqxBl2v/v3NJg83KZ9i/
            HNXrEViiBcBsRBZA40LavwAAAAAAABDA5Rzttbg10L/sbQvyQjDqvwAAAAAAABDA
            cEuuigRY8L8e18KlHbXJv4dzFlV7HwzArPBGFIuKob/IUk3/vIbxvwAAAAAAABDA
            2pTkz24aAsD5Oy9TC6X1v45dEs0rY/y/Ty1y/V7j/b8qmBp1zlkMwNWYhTKEBsa/
            PyVmSBvnub9z+SuWA1a6vwAAAAAAABDAAAAAAAAAEMD6XITM64nhv70ES00z7dO/
            h3HUJLxb5b8AAAAAAAAQwAAAAAAAABDAP2IpchPbCMAD9R7K9pgCwDPEs7ANH+C/
            3XRDUw82gb9oVz+ongj1v22P7UbcveC/1AGzPXbbZr9SoVFrQBDOv25J++sQ2tC/
            zE80vSalu7+nGQZSUa3Jv/W5OBxa3Oe/o1hxKg5w5r/lsNaxMsbXv9tSfuAZkcS/
            3n+YYgh+sr9HgoVNksTUv6MQECqhZ8C/hAD6G7FBp7/2g31q5iP8vwAAAAAAABDA
            J1PLegMj5L8AAAAAAAAQwNfoXALuPvO/AAAAAAAAEMDQKTjNW14BwGhFV09cZOq/
            AAAAAAAAEMC0i5Brn6ncv1Yof7kOvPC/AAAAAAAAEMB10peWgnDyv5tUG6sYMNW/
            6YZF/B0O5r/yhidC/C+kv7VYYmzjnv2/v50DsMQL5L8DhzvbjI/6v8drzicYWba/
            AODBm5gYkb/zFRDPnYayv3BUGiHqgwHAEGAiXvhTD8CRvE87IMP2v5obieSqG+m/
            aANYh5jZyr9OnA6KZEzTv9b2te9QM8+/wshkCzS5r7+OjFr6Dizgv78Ud/Ai48C/
            +Hw1RuYuA8AmnSFfRHTVv+al4b6JE9S/51vcb3fjo79x0btHhji+vy4hPxJDxfS/
            ++ByiidxD8BVO5U8JKf6v7kWARLdWvG/1WQsOTQo4L+jlnk+U2b6v5p/v/lPdOC/
            Ki5RWEjKB8BlPJVodUfPv/ucbIH1wuO/6XPtQPp1AcDsdq3GHsMOwAAAAAAAABDA
            AAAAAAAAEMDwzUVGOPD1vwAAAAAAABDAAAAAAAAAEMCUV2LcqbsHwOkgJnuh4fu/
            xmh11wf8BcCAq4mrdOMPwAg4ms0xnfG/AAAAAAAAEMD16tSgqqQJwMWA1J3xAgrA
            mr8KFeG96b8ZgNsAjqX6v9uDT2WSzPm/Gctutp0IDMCquWLjyvYCwN8imnN30fG/
            20pDXtlU4L8F8Aj9xFLxv2Za2i+Baeq/W+aBRXZtCcB6vAT9dXrfvyj85dV7nMG/
            iiM3nbp0oL8AAAAAAAAQwKI3zL4Q3wjAAAAAAAAAEMAb6CFohHjkvxJRrlbXneS/
            +/6SVD2nDMB1loURl9H9v7vZKFatmvK/ixa5jjkkCMAAAAAAAAAQwCLOcWpaVtG/
            C9OnUKAKB8DG2ub6MD74v/5W/rTOdeO/AAAAAAAAEMAAAAAAAAAQwAAAAAAAABDA
            3Jx4/HgZ4b8Pw35ks3HnvzEn0tmzJgjAsakacws/D8AqoSr58hYPwLxK+KKDENG/
            ayePCV/v3r/dkuFiFt3UvyD6hadfrwzA2LQDGxqa2b/fbvMpwgLdvwAAAAAAABDA
            AAAAAAAAEMAAAAAAAAAQwEsltgUyEse/bJTd+lQ+AsAOtWE5gjsOwO1y3nkdR/G/
            AAAAAAAAEMC+4hpqjVDAv3dzVQI3bQbAi0X3F6m8AcDrqSY3vBj0vwAAAAAAABDA
            AAAAAAAAEMDGqaYimcfNv7g514H2a+a/sOHfTomv578AAAAAAAAQwF+W7BimTvS/
            BkOJkmtCA8AAAAAAAAAQwPccfVmTcuy/6flkOnFx8r8V+g3KX+P1v04Z7izQqLi/
            wDado3+M67+IpaFeOaLkvydPoj6JUtW/I080efYFyr+K5zf3xaPgv8SRnMM6n9u/
            UP0Qyy7m3L/LL0oerOTNv4cAPv++ptO/A+qaduN527/QD5rCmzECwIPYSAiLrcy/
            LJaV95QE7r8ZcQTANPXev9PX3728ocG/8XxViO/tzr+YibxTkD+Bv+ukcsJIgw3A
            jElHDNcxxb+qJSznf9apvwAAAAAAABDAMeLm0M1d9L8AAAAAAAAQwL9i+1gqtOS/
            TL/Arn44o7+igPFo1Nnzv9+fnsDEBOO/t+NvveCPAcBcg7hDabrUv0AvrrsA7Pa/
            egQfAIyUwL9icy++ymwEwEIqDBmYGwfAm3ondnC5A8CIIyNOhgb/v8QoOFA6xAHA
            tk1ra1LAp7/XS9cvELnWv6+3As0r4eK/AAAAAAAAEMAAAAAAAAAQwAAAAAAAABDA
            w04u6w2V6r9SZ5vja/Hlv+KsYnDWBvC/Tn8BzR8e4b9kgZuVO/LAvzW2bxCbtg/A
            kNOaCjv7A8DJeYEBVlj7vyxInx9P8te/fNfo35fw9r/3rCKrxFDiv2VlQKNNZvS/
            p8pQQaMw6r+Daz0COZbcv/hrHVkLy+q/AAAAAAAAEMCi5z9TGoXtv3/4diV2i/S/
            Hjv9j5Gt+L9xlxYxHyr/v4zACFofU/O/5tgUcWYBC8AwO3B8uvnav2FbvXmkJdK/
            AAAAAAAAEMDh029xSjv9vwlfoy7Hjf+/po6lbjUV6L8W38gxmnn2vz+mkZ4o9rm/
            aWkaPviWy78AAAAAAAAQwFZY07tGbeW/AAAAAAAAEMDtSV9e2ovkv1r6jysnyOi/
            vYLZ1/qK27+ZlQ9xdZoGwAAAAAAAABDAAAAAAAAAEMASPrBytssGwNpsMgcirVu/
            W7Dy4fjF2b+H2w0Sz+v6v08qp1bwhda/zewNvZxSyr9TltpG1zkLwIdVWWN0xPK/
            dgFr5Tfl2L+Sy6qqYxLWv1jELe4ARua/XVMLxnJ1BMDevjtG2HPdv6tVnNb5mfO/
            mUS6JMCMA8AAAAAAAAAQwHiV6PoMtJe/lnDO8BMM7L8HFxMp5030vwAAAAAAABDA
            diit+AgS279VlLlTxRHHv+e0Q3gzQQDA/16H8cUTDMALUxSo88/vv6TV/5Vx0Py/
            OpcjNHONC8Al92KrboIFwBMmlIna4si/dxHkqfI28r8AAAAAAAAQwFPsrNaCb/S/
            ljvZH9l2CcBtRRlXxQ+kvwAAAAAAABDACtwc87K65r9eBjlq8d74v2Mw4KFh3wbA
            JtJpMX2x/78DNinCToz8v/D3WY2VK/+/AAAAAAAAEMAibicIsWXwv0ShzBR+2fO/
            m7Xmn8d37b/K9cZN8C8IwAAAAAAAABDAoobgm/H2ob9THxagLlTZvyLDkrS3oHK/
            UKrz9iBJ6L+AOZoUhCDrv/6wX6svNs+/ML0rPM7g0L9wqtRX+UUGwKYyeqeRMN2/
            W/NuLrRY87/7OAQC3739v2Y0BT6zxfG/QAO06nV7AMAY5+i9o5vSv2nCYN4xE++/
            8/rjjrwC4b8W8VHPWIv0v10I8Y7E9eW/wYw0M1yp9r+jCNBuKEXjv+v/rk411vC/
            kGpx74Ibk78BGqWxOBXHvwAAAAAAABDAYTnbu3Rss7/7BsTUiFjbv5a+sXZKhte/
            dI+4Ik2LxL/CNRkbHAX/v7NO3XnrJw7AAAAAAAAAEMBjdid+BQfZv2d4uqc0+sC/
            IeVs34UEBcBvgVwoDEPTvwAAAAAAABDAFb6PsJCWrb8yyliasmq1vxcOFSbw/3+/
            AAAAAAAAEMBOE7h18fCsvwAAAAAAABDA/NtBauXU+b+P7b7+nkYDwJ1zP8nG1fO/
            d9Ude2np7L8AAAAAAAAQwAAAAAAAABDA9e06t8Fy/L8AAAAAAAAQwDThbYvDYK2/
            50pZFXlk379M4Gppgzr8vwAAAAAAABDASELfRcpA4b+I53GtsSEOwFmjS7UfEe2/
            RKnKu43e9r+VO9nmTNPyv8n++W+vhbu/KqtFgcJC+L8AAAAAAAAQwLqoUB4Sysm/
            ZIdcw92h978iGes0wgD/v7eTmNeal/O/MYKDnaS+AcAuMv1nrKcGwAAAAAAAABDA
            AAAAAAAAEMCJ+DEKAgXov+GXgCmQDuS/1Alz8hWa4r/QU/F5QR/4vwAAAAAAABDA
            AAAAAAAAEMAgVCwk0ycDwJI5KcWyXfu/25VjVjxABMC5fE8SN8zov0ifBDOZfvm/
            BGjezN3p7L8jhiRvStrfvyT88cfkaLG/AAAAAAAAEMDy3vOTSObXv847o0wxEvO/
            +T6tRcvt5r8Vt/nJ1535v0LUEu+bsP+/qFnmYjCHAcAKfPMHw678vwAAAAAAABDA
            3IbG+vkX9r9mCDoKRfkEwC+vsIdOYgLA8vexU4ZJ+78AAAAAAAAQwMbZOjNF//S/
         index: !!binary |
            aSAgICAgICAgICAgICAgICAgICAgICAgoAEAAJwBAACfAQAAlAEAABIDAACXAQAA
            mwEAAAYDAAAFAwAABwMAAKoBAACjAQAADAMAAKQBAACmAQAApwEAAKgBAACsAQAA
            CQMAAAgDAAAfAwAAgwEAAB4DAAAdAwAAHAMAAHgBAAB5AQAAJQMAACQDAAB9AQAA
            jgEAABUDAACQAQAAFwMAAJIBAACTAQAAGwMAAIkBAACLAQAAjAEAABkDAAD7AgAA
            zAEAAM4BAADPAQAAyAEAAMQBAADFAQAA/AIAAMcBAADJAQAAygEAAMsBAADVAQAA
            1gEAANcBAADYAQAA2QEAANoBAADQAQAA0QEAAPgCAAD3AgAAtgEAALQBAAC1AQAA
            twEAALIBAAC9AQAAvgEAAL8BAADBAQAAwwEAALkBAAAAAwAAvAEAACEBAAAfAQAA
            JAEAAFsDAABaAwAAWAMAAFcDAAA1AQAASwMAAEgDAABHAwAAPAEAACgBAABQAwAA
            TwMAAE0DAABMAwAAYQMAAF8DAABlAwAAEgEAABMBAABcAwAAHAEAABYBAAAYAQAA
            GQEAAC0DAABmAQAAZwEAADEDAABdAQAALwMAAF8BAABzAQAAKAMAACYDAAB1AQAA
            dgEAACsDAAAqAwAAMwMAACkDAABFAwAAQwEAAEYBAABHAQAARAMAAEwBAABNAQAA
            QwMAAEEDAAA9AQAAPgEAAEABAABYAQAAOAMAADcDAABZAQAANAMAAFoBAABAAwAA
            PwMAAD4DAABUAQAAVQEAAFYCAABPAgAAugIAALkCAAC4AgAAaQIAAGoCAABbAgAA
            XgIAAL4CAABfAgAAYQIAAEICAABEAgAA0AIAAM8CAAA/AgAASQIAAMoCAADJAgAA
            SwIAAMYCAABHAgAASAIAAGsCAACdAgAAnAIAAIkCAACKAgAAmwIAAIMCAAB+AgAA
            gQIAAIICAACEAgAAogIAAIYCAACVAgAAlwIAAI8CAACYAgAAsAIAALMCAABxAgAA
            sgIAAK8CAABsAgAAbgIAAG8CAABwAgAAqQIAAKsCAAB3AgAArgIAAK0CAAB5AgAA
            7wEAAPACAADxAQAA8gEAAPYBAADqAQAA6wEAAOwBAADtAQAA7gEAAP4BAAD/AQAA
            6wIAAPcBAAD7AQAA/QEAAN0BAAD0AgAA3wEAANsBAAD2AgAA5gEAAOcBAADpAQAA
            4wEAAOQBAAAgAgAAIQIAACICAADWAgAAJgIAACcCAAAoAgAA1wIAAC4CAAAwAgAA
            MwIAADQCAAA1AgAA0wIAADYCAADSAgAAKQIAACoCAAArAgAA1QIAANgCAAAtAgAA
            DgIAAOACAAAQAgAA3wIAABICAADnAgAA5gIAAOUCAAAYAgAAGgIAANkCAADeAgAA
            FQIAAI0AAACOAAAAjwAAAJ0DAACSAAAAngMAAJMAAACLAAAAnwMAAIwAAACaAAAA
            lwAAAJgAAACZAAAAmwAAAJQAAACbAwAAmgMAAJkDAACJAAAAcQAAAHIAAABzAAAA
            agAAAKEDAACDAAAAewAAAHwAAACAAAAAdAAAALYAAAC3AAAAuQAAAI8DAACyAAAA
            tAAAAMAAAACNAwAAvAAAAL4AAAC/AAAApgAAAJUDAACUAwAAqQAAAKoAAACfAAAA
            ogAAAKMAAACuAAAArwAAAGkAAAAmAAAAJwAAACgAAAApAAAAKgAAACQAAAAlAAAA
            NQAAADYAAAA3AAAAOAAAALgDAAA5AAAAOgAAAC0AAAAvAAAAMAAAALsDAAAzAAAA
            DAAAAA0AAAADAAAAwgMAAAUAAADBAwAAwAMAAAkAAAAKAAAAHQAAAB4AAAAgAAAA
            vQMAABAAAAARAAAAEgAAABMAAACwAwAAUwAAAFUAAABWAAAAsgMAAFAAAABRAAAA
            XgAAAF8AAABgAAAAYgAAAGUAAABnAAAAWAAAAFkAAACuAwAAqwMAAFwAAACoAwAA
            QwAAADsAAAA8AAAAPQAAALcDAABAAAAAQQAAAEkAAAC1AwAASgAAALYDAAC0AwAA
            swMAAE0AAABHAAAAggMAAIADAADRAAAA4wAAANIAAADQAAAAdgMAAOEAAAB3AwAA
            zQAAAOAAAACGAwAAhwMAAG8DAAByAwAA2gAAANkAAADYAAAA1wAAAAEBAABuAwAA
            dAMAANQAAAADAQAAfwMAANYAAADoAAAAxgAAANwAAADFAAAA/AAAAOYAAAB5AwAA
            /wAAAO8AAADwAAAAxAAAAHEDAAB4AwAAEQEAAN4AAAALAQAAigMAAOUAAADKAAAA
            agMAAPoAAABsAwAAvAIAAL8CAAC6AwAAvQIAAMECAADAAgAAywIAAEkDAABKAwAA
            RgMAAE4DAADIAgAAxwIAAM0CAADMAgAAwwIAAFUDAADCAgAAxAIAAHMDAAC5AwAA
            UQMAAFIDAABTAwAAVAMAAMUCAAB1AwAAngIAAL4DAACfAgAAoAIAAKECAACjAgAA
            awMAAGADAAC/AwAAZgMAAJkCAABnAwAAaQMAAGQDAABjAwAAYgMAAJoCAABoAwAA
            tQIAADkDAABwAwAAWQMAALcCAAC8AwAAuwIAAFYDAAC2AgAArAIAAKcCAACkAgAA
            pQIAAKYCAACoAgAAqgIAALECAAC0AgAAXgMAAF0DAABtAwAAlgMAAIEDAAD1AgAA
            IwMAACIDAAAhAwAAIAMAAPoCAAAWAwAAFAMAABMDAACTAwAAkgMAAIQDAAAaAwAA
            gwMAAIUDAAAYAwAA+QIAAPECAADuAgAA7wIAACcDAACXAwAA8gIAAPMCAAB+AwAA
            nAMAAJgDAAADAwAAjAMAAAQDAACOAwAAAQMAAAIDAAAKAwAACwMAAA0DAACIAwAA
            iQMAAIsDAAD9AgAA/gIAAJEDAACQAwAADgMAABEDAAAQAwAA/wIAAA8DAAClAwAA
            pAMAAKcDAACmAwAAOgMAANoCAAA2AwAAfAMAAKMDAAA7AwAAogMAANECAABCAwAA
            1AIAAHoDAACxAwAAewMAAKwDAACqAwAAqQMAAD0DAAA8AwAArwMAAK0DAADpAgAA
            6gIAAOwCAADoAgAAoAMAAOQCAAB9AwAA7QIAACwDAADjAgAA3QIAANsCAADcAgAA
            NQMAAC4DAADiAgAAMgMAAM4CAADhAgAAMAMAAOwAAADtAAAA7gAAAPEAAADyAAAA
            8wAAAPQAAADrAAAA9QAAAPYAAADnAAAA6QAAAOoAAAD3AAAA+AAAAPkAAAD7AAAA
            /QAAAP4AAADTAAAA1QAAAM4AAADPAAAA5AAAANsAAADdAAAAAAEAAN8AAADiAAAA
            HQEAAB4BAAAXAQAAFQEAABoBAAAbAQAALQEAAC4BAAAvAQAAMAEAADEBAAAyAQAA
            MwEAACABAAAiAQAAIwEAACUBAAAmAQAAJwEAACkBAAAqAQAAKwEAACwBAAAHAQAA
            CAEAAAkBAAAKAQAABgEAAAwBAAANAQAADgEAAAIBAAAEAQAABQEAABQBAAAPAQAA
            EAEAAE8AAABSAAAAVAAAAFcAAABaAAAARAAAAEUAAABGAAAAWwAAAEgAAABLAAAA
            TAAAAE4AAABuAAAAbwAAAHAAAABtAAAAdQAAAGMAAABdAAAAYQAAAEIAAABkAAAA
            ZgAAAGgAAABrAAAAbAAAAA4AAAAPAAAAFAAAABUAAAAWAAAAFwAAAAAAAAABAAAA
            AgAAAAQAAAAYAAAABgAAAAcAAAAIAAAACwAAADIAAAA0AAAAPgAAAD8AAAAZAAAA
            GgAAABsAAAAcAAAAHwAAACEAAAAiAAAAdgAAACMAAAArAAAALAAAAC4AAAAxAAAA
            uAAAALoAAACsAAAArQAAALAAAACxAAAAswAAALUAAADJAAAAywAAAMwAAAC7AAAA
            vQAAAMEAAADCAAAAwwAAAKsAAADHAAAAyAAAAIoAAACQAAAAkQAAAIUAAAB3AAAA
            eAAAAHkAAAB6AAAAfQAAAH4AAAB/AAAAgQAAAIIAAACEAAAAhgAAAIcAAACIAAAA
            pwAAAKAAAAChAAAApAAAAKUAAACoAAAAlQAAAJYAAACcAAAAnQAAAJ4AAAA8AgAA
            PQIAAD4CAABAAgAAQQIAAEMCAABFAgAARgIAAEoCAAA6AgAAOAIAADkCAAA7AgAA
            VwIAAFgCAABZAgAAWgIAAFwCAABdAgAAYAIAAGICAABjAgAATAIAAE0CAAA3AgAA
            TgIAAFACAABRAgAAUgIAAFMCAABUAgAAVQIAAAUCAAAGAgAABwIAAAgCAAAJAgAA
            CgIAAAsCAAAMAgAADQIAAA8CAAARAgAAEwIAABQCAAAWAgAAFwIAAPwBAAAAAgAA
            AQIAAAICAAADAgAABAIAACMCAAAkAgAAJQIAACwCAAAvAgAAMQIAADICAAAZAgAA
            GwIAABwCAAAdAgAAHgIAAB8CAAB9AgAAfwIAAIACAAB8AgAAhQIAAHoCAAB7AgAA
            kAIAAJECAACSAgAAkwIAAJQCAACWAgAAhwIAAIgCAACLAgAAjAIAAI0CAACOAgAA
            aAIAAGQCAABlAgAAZgIAAGcCAAB0AgAAdQIAAHYCAAB4AgAAbQIAAHICAABzAgAA
            awEAAGMBAABkAQAAZQEAAGgBAABpAQAAagEAAGwBAABtAQAAbgEAAG8BAABbAQAA
            XAEAAF4BAABgAQAAYQEAAGIBAAB0AQAAdwEAAHoBAAB7AQAAfAEAAH4BAAB/AQAA
            gAEAAHABAABxAQAAcgEAAEsBAABOAQAATwEAAFABAABRAQAASgEAAFIBAAA0AQAA
            NgEAADcBAAA4AQAAOQEAADoBAAA7AQAAPwEAAEEBAABCAQAARAEAAEUBAABIAQAA
            SQEAAFYBAABXAQAAUwEAALEBAACzAQAAuAEAALoBAAC7AQAAwAEAAMIBAAClAQAA
            qQEAAKsBAACtAQAArgEAAK8BAACwAQAA5QEAAOgBAADwAQAA4gEAAPMBAAD0AQAA
            9QEAAPgBAAD5AQAA+gEAAMYBAADNAQAA0gEAANMBAADUAQAA3AEAAN4BAADgAQAA
            4QEAAI0BAACBAQAAggEAAIQBAACFAQAAhgEAAIcBAACIAQAAigEAAJgBAACZAQAA
            mgEAAJ0BAACeAQAAlgEAAKEBAACiAQAAjwEAAJEBAACVAQAA
